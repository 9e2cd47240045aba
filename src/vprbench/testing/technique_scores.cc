#include "vprbench/testing/technique_scores.h"

#include <chrono>

namespace vprbench::testing {

ScoredOutput materialised(TechniqueOutput output) {
  ScoredOutput out;
  static_cast<TechniqueOutput&>(out) = std::move(output);
  BlockScorer& scorer = *out.scorer;
  const auto start = std::chrono::steady_clock::now();
  out.scores = ScoreMatrix(scorer.num_queries(), scorer.num_refs());
  scorer.score_block(0, out.scores.rows, 0, out.scores.cols, out.scores.values.data(), out.scores.cols);
  if (out.scores_precomputed) return out;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (out.match_time_from_scorer && out.scores.rows * out.scores.cols != 0)
    out.timing.match_s_per_pair = scorer.kernel_seconds() / static_cast<double>(out.scores.rows * out.scores.cols);
  out.timing.match_wall_s = out.timing.match_wall_s.value_or(0.0) + seconds;
  finish_match_timing(out);
  return out;
}

ScoredOutput evaluate_whole(Technique& technique, const Dataset& dataset, const RunContext& context) {
  return materialised(technique.evaluate(dataset, context));
}

ScoredOutput load_precomputed_whole(const PrecomputedOptions& options, const std::string& dataset_name) {
  return materialised(load_precomputed(options, dataset_name));
}

}  // namespace vprbench::testing
