#pragma once
#include <cstddef>
#include <vector>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/search/score_matrix.h"

namespace vprbench {

// What the metrics need of one query, so that they never need the full Q x R matrix (maps of millions of
// references feed this from a streaming search instead).
struct QueryRanking {
  int top1_ref = -1;               // best-scoring ref (first index among equal best scores, like numpy argmax)
  double top1_score = 0.0;         // its score: the query's confidence
  std::vector<int> top_refs;       // the K best refs, best first (ties: lower index first)
  std::vector<double> top_scores;  // their scores, aligned with top_refs
  // 0-based rank of each ground-truth ref of this query in its full score row (rank = number of refs with
  // a strictly higher score, plus the number of equal-scoring refs before it by index), sorted ascending.
  std::vector<std::size_t> gt_ranks;
  std::size_t num_nan = 0;  // NaN scores in the row (such a query is reported, never silently ranked)
};

// Summarises every row of `scores` keeping the `k` best refs. `gt` gives the ground-truth refs whose
// ranks are recorded. Rows with NaN scores get num_nan > 0; NaNs are ranked below every number.
std::vector<QueryRanking> rank_queries(const ScoreMatrix& scores, const GroundTruth& gt, std::size_t k);

}  // namespace vprbench
