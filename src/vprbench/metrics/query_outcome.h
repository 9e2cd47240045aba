#pragma once
// What every threshold-based metric needs of one query, derived once from its ranking and ground truth.
#include <cstddef>
#include <vector>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/search/query_ranking.h"

namespace vprbench::metrics_detail {

struct QueryOutcome {
  double confidence = 0.0;  // top-1 score; -inf for a query with no finite score
  bool correct = false;     // top-1 ref is in the ground truth (never for a true negative)
  bool has_match = false;   // non-empty ground truth
};

// Per query: confidence, correctness, whether it has a match. A query whose scores are all non-finite (or
// whose producer gave a non-finite top-1 score) has no answer: it is wrong, with confidence -inf, i.e. it is
// accepted only at the lowest threshold of all. `no_answer` counts those queries.
std::vector<QueryOutcome> query_outcomes(const std::vector<QueryRanking>& rankings, const GroundTruth& gt,
                                         std::size_t& no_answer);

}  // namespace vprbench::metrics_detail
