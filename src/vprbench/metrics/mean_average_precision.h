#pragma once
// Mean average precision over all ground-truth refs of each query (retrieval style, from the full score
// row): AP_q = (1 / |G_q|) * sum_j (j + 1) / (rank_j + 1) over the sorted 0-based ranks of G_q.
#include <vector>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/search/query_ranking.h"

namespace vprbench::metrics_detail {

// Mean over the queries that have a match; undefined when none has. Throws vprbench::Error when a
// ranking's gt_ranks does not match its ground truth (a producer bug, not a data property).
MetricValue compute_map(const std::vector<QueryRanking>& rankings, const GroundTruth& gt);

}  // namespace vprbench::metrics_detail
