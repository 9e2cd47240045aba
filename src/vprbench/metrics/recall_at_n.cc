#include "vprbench/metrics/recall_at_n.h"

#include <numeric>
#include <string>

#include "vprbench/core/error.h"

namespace vprbench::metrics_detail {

std::vector<int> default_recall_at(Protocol protocol) {
  std::vector<int> ns(protocol == Protocol::kVprBench ? 19 : 20);
  std::iota(ns.begin(), ns.end(), 1);
  return ns;
}

std::map<int, MetricValue> compute_recall_at_n(const std::vector<QueryRanking>& rankings, const GroundTruth& gt,
                                               std::size_t num_refs, const std::vector<int>& ns, Protocol protocol) {
  for (const int n : ns)
    if (n < 1) throw Error("--recall-at: N must be at least 1 (got " + std::to_string(n) + ")");
  // vprbench divides by every query, true negatives included (they can never be hits); standard by the
  // queries that have a match.
  std::size_t denominator = rankings.size();
  if (protocol == Protocol::kStandard) {
    denominator = 0;
    for (std::size_t q = 0; q < gt.num_queries(); ++q) denominator += gt.refs[q].empty() ? 0 : 1;
  }
  std::map<int, MetricValue> out;
  for (const int n : ns) {
    if (static_cast<std::size_t>(n) > num_refs) {
      out[n] = MetricValue::undefined("N = " + std::to_string(n) + " is more than the " + std::to_string(num_refs) +
                                      " references in the map");
      continue;
    }
    if (denominator == 0) {
      out[n] = MetricValue::undefined(rankings.empty() ? "no queries" : "no query has a match in the map");
      continue;
    }
    // gt_ranks is sorted, so the best-ranked ground-truth ref decides (ties broken by lower index; the
    // original's argpartition breaks them arbitrarily).
    std::size_t hits = 0;
    for (const auto& r : rankings) hits += !r.gt_ranks.empty() && r.gt_ranks.front() < static_cast<std::size_t>(n);
    out[n] = MetricValue::of(static_cast<double>(hits) / static_cast<double>(denominator));
  }
  return out;
}

}  // namespace vprbench::metrics_detail
