#include <chrono>

#include "vprbench/technique/technique.h"

namespace vprbench {

void materialise_scores(TechniqueOutput& output) {
  if (!output.scorer) return;
  const auto start = std::chrono::steady_clock::now();
  BlockScorer& scorer = *output.scorer;
  output.scores = ScoreMatrix(scorer.num_queries(), scorer.num_refs());
  scorer.score_block(0, output.scores.rows, 0, output.scores.cols, output.scores.values.data(), output.scores.cols);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (output.match_time_from_scorer && output.scores.rows * output.scores.cols != 0)
    output.timing.match_s_per_pair =
        scorer.kernel_seconds() / static_cast<double>(output.scores.rows * output.scores.cols);
  output.timing.match_wall_s = output.timing.match_wall_s.value_or(0.0) + seconds;
  finish_match_timing(output);
  output.scorer.reset();
}

void finish_match_timing(TechniqueOutput& output) {
  if (!output.match_time_after_search || !output.scorer) return;
  output.match_time_after_search = false;  // once: a second call would time the queries again
  const std::optional<MatchTimeMeasurement> m = output.scorer->match_s_per_pair_after_search();
  if (!m) return;
  output.timing.match_s_per_pair = m->seconds_per_pair;
  if (m->from_search_rows)
    output.timing.source.append(", t_m from the matching's own " + std::to_string(m->queries) + " rows");
}

}  // namespace vprbench
