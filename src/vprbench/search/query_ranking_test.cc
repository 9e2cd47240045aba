// rank_queries on hand-made rows: top-1 like numpy argmax, ties by index, NaN and +-inf below every number.
#include "vprbench/search/query_ranking.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"

namespace vprbench {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

ScoreMatrix matrix(const std::vector<std::vector<double>>& rows) {
  ScoreMatrix m(rows.size(), rows.empty() ? 0 : rows[0].size());
  for (std::size_t q = 0; q < rows.size(); ++q)
    for (std::size_t r = 0; r < rows[q].size(); ++r) m.at(q, r) = rows[q][r];
  return m;
}

GroundTruth truth(std::vector<std::vector<int>> refs) {
  GroundTruth gt;
  gt.refs = std::move(refs);
  return gt;
}

TEST(RankQueries, TopOneTopKAndGroundTruthRanks) {
  const auto rankings = rank_queries(matrix({{0.2, 0.9, 0.5, 0.7}}), truth({{0, 2}}), 3);
  ASSERT_EQ(rankings.size(), 1u);
  EXPECT_EQ(rankings[0].top1_ref, 1);
  EXPECT_EQ(rankings[0].top1_score, 0.9);
  EXPECT_EQ(rankings[0].top_refs, (std::vector<int>{1, 3, 2}));
  EXPECT_EQ(rankings[0].gt_ranks, (std::vector<std::size_t>{2, 3}));  // 0.5 is third, 0.2 last
  EXPECT_EQ(rankings[0].num_nan, 0u);
}

TEST(RankQueries, TiesGoToTheLowerIndex) {
  const auto rankings = rank_queries(matrix({{0.5, 0.8, 0.8, 0.8}}), truth({{3, 2}}), 4);
  EXPECT_EQ(rankings[0].top1_ref, 1);  // first of the equal best, as numpy argmax
  EXPECT_EQ(rankings[0].top_refs, (std::vector<int>{1, 2, 3, 0}));
  EXPECT_EQ(rankings[0].gt_ranks, (std::vector<std::size_t>{1, 2}));  // sorted ascending
}

TEST(RankQueries, NanRanksBelowEveryNumberAndIsCounted) {
  const auto rankings =
      rank_queries(matrix({{kNaN, -5.0, kNaN, -7.0}, {kNaN, kNaN, kNaN, kNaN}}), truth({{0, 3}, {2}}), 4);
  EXPECT_EQ(rankings[0].top1_ref, 1);
  EXPECT_EQ(rankings[0].top1_score, -5.0);
  EXPECT_EQ(rankings[0].num_nan, 2u);
  EXPECT_EQ(rankings[0].top_refs, (std::vector<int>{1, 3, 0, 2}));
  EXPECT_EQ(rankings[0].gt_ranks, (std::vector<std::size_t>{1, 2}));
  // A row of only NaN has no answer.
  EXPECT_EQ(rankings[1].top1_ref, -1);
  EXPECT_TRUE(std::isinf(rankings[1].top1_score) && rankings[1].top1_score < 0);
  EXPECT_EQ(rankings[1].num_nan, 4u);
  EXPECT_EQ(rankings[1].gt_ranks, (std::vector<std::size_t>{2}));
}

// +inf and -inf rank exactly as NaN does: below every finite score, among themselves by index, never a
// top-1; they are counted apart from NaN. (Before, +inf was the query's top-1 and nothing was counted.)
TEST(RankQueries, InfinitiesRankLikeNanAndAreCounted) {
  const double inf = std::numeric_limits<double>::infinity();
  const auto rankings =
      rank_queries(matrix({{inf, 0.5, -inf, kNaN, 0.7}, {-inf, inf, -inf, inf, kNaN}}), truth({{0, 4}, {1}}), 5);
  EXPECT_EQ(rankings[0].top1_ref, 4);
  EXPECT_EQ(rankings[0].top1_score, 0.7);
  EXPECT_EQ(rankings[0].top_refs, (std::vector<int>{4, 1, 0, 2, 3}));
  EXPECT_EQ(rankings[0].gt_ranks, (std::vector<std::size_t>{0, 2}));  // 0.7 first; +inf after both finite
  EXPECT_EQ(rankings[0].num_nan, 1u);
  EXPECT_EQ(rankings[0].num_infinite, 2u);
  EXPECT_EQ(rankings[0].num_non_finite(), 3u);
  // Nothing finite: no answer, as for a row of NaN.
  EXPECT_EQ(rankings[1].top1_ref, -1);
  EXPECT_TRUE(std::isinf(rankings[1].top1_score) && rankings[1].top1_score < 0);
  EXPECT_EQ(rankings[1].top_refs, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(rankings[1].gt_ranks, (std::vector<std::size_t>{1}));
  EXPECT_EQ(rankings[1].num_infinite, 4u);
}

TEST(RankQueries, KLargerThanTheMapAndZero) {
  const auto all = rank_queries(matrix({{0.1, 0.3}}), truth({{}}), 10);
  EXPECT_EQ(all[0].top_refs, (std::vector<int>{1, 0}));
  EXPECT_TRUE(all[0].gt_ranks.empty());
  const auto none = rank_queries(matrix({{0.1, 0.3}}), truth({{0}}), 0);
  EXPECT_TRUE(none[0].top_refs.empty());
  EXPECT_EQ(none[0].top1_ref, 1);
  EXPECT_EQ(none[0].gt_ranks, (std::vector<std::size_t>{1}));
}

TEST(RankQueries, BadInputThrowsOneLineErrors) {
  EXPECT_THROW(rank_queries(matrix({{0.1, 0.3}}), truth({{0}, {1}}), 1), Error);
  try {
    rank_queries(matrix({{0.1, 0.3}}), truth({{5}}), 1);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ref 5"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace vprbench
