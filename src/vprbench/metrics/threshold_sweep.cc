#include "vprbench/metrics/threshold_sweep.h"

#include <algorithm>

namespace vprbench::metrics_detail {

ThresholdSweep sweep_thresholds(std::span<const QueryOutcome> queries, std::span<const Side> sides) {
  std::vector<std::size_t> order;
  order.reserve(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i)
    if (sides[i] != Side::kExcluded) order.push_back(i);
  // Highest confidence first; the order inside a tie does not matter because a tie is one threshold.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return queries[a].confidence > queries[b].confidence; });
  ThresholdSweep sweep;
  std::size_t tp = 0, fp = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (sides[order[k]] == Side::kPositive)
      ++tp;
    else
      ++fp;
    const double confidence = queries[order[k]].confidence;
    const bool last_of_tie = k + 1 == order.size() || queries[order[k + 1]].confidence != confidence;
    if (!last_of_tie) continue;
    sweep.thresholds.push_back(confidence);
    sweep.tp.push_back(tp);
    sweep.fp.push_back(fp);
  }
  return sweep;
}

}  // namespace vprbench::metrics_detail
