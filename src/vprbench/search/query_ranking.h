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
  // Non-finite scores in the row (such a query is reported, never silently ranked): NaN, and +-infinity,
  // which no similarity should be and which rank exactly as NaN does (docs/metrics.md).
  std::size_t num_nan = 0, num_infinite = 0;
  std::size_t num_non_finite() const { return num_nan + num_infinite; }
};

// Summarises every row of `scores` keeping the `k` best refs. `gt` gives the ground-truth refs whose
// ranks are recorded. Rows with NaN or infinite scores get num_non_finite() > 0; such scores rank below
// every finite number, among themselves by index, and are never a query's top-1.
std::vector<QueryRanking> rank_queries(const ScoreMatrix& scores, const GroundTruth& gt, std::size_t k);

}  // namespace vprbench
