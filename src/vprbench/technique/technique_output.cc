#include "vprbench/technique/technique.h"

namespace vprbench {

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
