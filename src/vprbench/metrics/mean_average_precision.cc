#include "vprbench/metrics/mean_average_precision.h"

#include <string>

#include "vprbench/core/error.h"

namespace vprbench::metrics_detail {

MetricValue compute_map(const std::vector<QueryRanking>& rankings, const GroundTruth& gt) {
  double sum = 0.0;
  std::size_t queries = 0;
  for (std::size_t q = 0; q < rankings.size(); ++q) {
    const auto& ranks = rankings[q].gt_ranks;
    if (ranks.size() != gt.refs[q].size())
      throw Error("query " + std::to_string(q) + ": ranking holds " + std::to_string(ranks.size()) +
                  " ground-truth ranks but the ground truth lists " + std::to_string(gt.refs[q].size()) + " refs");
    if (ranks.empty()) continue;  // a true negative has nothing to retrieve
    double ap = 0.0;
    for (std::size_t j = 0; j < ranks.size(); ++j) ap += static_cast<double>(j + 1) / static_cast<double>(ranks[j] + 1);
    sum += ap / static_cast<double>(ranks.size());
    ++queries;
  }
  if (queries == 0) return MetricValue::undefined(rankings.empty() ? "no queries" : "no query has a match in the map");
  return MetricValue::of(sum / static_cast<double>(queries));
}

}  // namespace vprbench::metrics_detail
