#pragma once
// RecallRate@N: the share of queries with a ground-truth ref among their N best refs.
#include <cstddef>
#include <map>
#include <vector>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/search/query_ranking.h"

namespace vprbench::metrics_detail {

// The protocol's default list: vprbench 1..19 (the original's range(1, 20)), standard 1..20.
std::vector<int> default_recall_at(Protocol protocol);

// Throws vprbench::Error when an N is below 1. N > num_refs is undefined (the original crashes).
std::map<int, MetricValue> compute_recall_at_n(const std::vector<QueryRanking>& rankings, const GroundTruth& gt,
                                               std::size_t num_refs, const std::vector<int>& ns, Protocol protocol);

}  // namespace vprbench::metrics_detail
