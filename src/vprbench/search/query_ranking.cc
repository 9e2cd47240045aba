#include "vprbench/search/query_ranking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "vprbench/core/error.h"

namespace vprbench {

namespace {

// True when ref `a` ranks before ref `b` in `row`: higher score first, a non-finite score (NaN, +-inf)
// below every finite one, and equal scores (or two non-finite ones) in index order. This one order
// defines top1, top_refs and gt_ranks alike. +inf joins NaN at the bottom rather than ranking first: a
// similarity of +inf is a producer's failure (a division by zero, an overflow), not a perfect match, and
// letting it win would hand such a query a top-1 and a confidence above every real score.
bool ranks_before(const double* row, std::size_t a, std::size_t b) {
  const double sa = row[a], sb = row[b];
  const bool bad_a = !std::isfinite(sa), bad_b = !std::isfinite(sb);
  if (bad_a != bad_b) return bad_b;
  if (!bad_a && sa != sb) return sa > sb;
  return a < b;
}

QueryRanking rank_row(const double* row, std::size_t num_refs, const std::vector<int>& gt_refs, std::size_t q,
                      std::size_t k, std::vector<std::size_t>& order) {
  QueryRanking ranking;
  ranking.top1_score = -std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < num_refs; ++r) {
    const double s = row[r];
    if (!std::isfinite(s)) {
      ++(std::isnan(s) ? ranking.num_nan : ranking.num_infinite);
      continue;
    }
    // Strictly greater keeps the first index among equal best scores (numpy argmax).
    if (ranking.top1_ref < 0 || s > ranking.top1_score) {
      ranking.top1_ref = static_cast<int>(r);
      ranking.top1_score = s;
    }
  }

  const std::size_t keep = std::min(k, num_refs);
  if (keep > 0) {
    order.resize(num_refs);
    std::iota(order.begin(), order.end(), std::size_t{0});
    const auto before = [row](std::size_t a, std::size_t b) { return ranks_before(row, a, b); };
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep), order.end(), before);
    ranking.top_refs.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep));
    ranking.top_scores.reserve(keep);
    for (const int r : ranking.top_refs) ranking.top_scores.push_back(row[r]);
  }

  // Rank of each ground-truth ref = number of refs that rank before it; one pass over the row per ref is
  // cheap because ground-truth lists are short, and it needs no sorted copy of the row.
  ranking.gt_ranks.reserve(gt_refs.size());
  for (const int g : gt_refs) {
    if (g < 0 || static_cast<std::size_t>(g) >= num_refs)
      throw Error("ground truth of query " + std::to_string(q) + " names ref " + std::to_string(g) + ", outside the " +
                  std::to_string(num_refs) + " references of the score matrix");
    std::size_t rank = 0;
    for (std::size_t r = 0; r < num_refs; ++r)
      if (ranks_before(row, r, static_cast<std::size_t>(g))) ++rank;
    ranking.gt_ranks.push_back(rank);
  }
  std::sort(ranking.gt_ranks.begin(), ranking.gt_ranks.end());
  return ranking;
}

}  // namespace

std::vector<QueryRanking> rank_queries(const ScoreMatrix& scores, const GroundTruth& gt, std::size_t k) {
  if (scores.values.size() != scores.rows * scores.cols)
    throw Error("score matrix: holds " + std::to_string(scores.values.size()) + " values but claims " +
                std::to_string(scores.rows) + " x " + std::to_string(scores.cols));
  if (scores.rows != gt.num_queries())
    throw Error("score matrix has " + std::to_string(scores.rows) + " query rows but the ground truth has " +
                std::to_string(gt.num_queries()) + " queries");
  std::vector<QueryRanking> rankings;
  rankings.reserve(scores.rows);
  std::vector<std::size_t> order;  // reused across rows
  for (std::size_t q = 0; q < scores.rows; ++q)
    rankings.push_back(rank_row(scores.row(q), scores.cols, gt.refs[q], q, k, order));
  return rankings;
}

}  // namespace vprbench
