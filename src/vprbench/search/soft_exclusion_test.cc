#include "vprbench/search/soft_exclusion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vprbench/search/query_ranking.h"

namespace vprbench {
namespace {

TEST(SoftExclusion, SoftRefThatWouldBeAWrongTop1IsNeverRetrieved) {
  // Query 0: ref 0 (soft: near the place but not a positive) scores best, ref 1 is the positive.
  // Without the soft ground truth the top-1 is ref 0, a wrong match; with it, ref 1, correct.
  ScoreMatrix s(2, 3);
  s.at(0, 0) = 0.9, s.at(0, 1) = 0.8, s.at(0, 2) = 0.1;
  s.at(1, 0) = 0.2, s.at(1, 1) = 0.3, s.at(1, 2) = 0.7;
  GroundTruth gt;
  gt.refs = {{1}, {2}};
  EXPECT_EQ(rank_queries(s, gt, 3)[0].top1_ref, 0);
  EXPECT_EQ(move_soft_refs_to_bottom(s, {{0}, {}}), 1u);
  const auto ranked = rank_queries(s, gt, 3);
  EXPECT_EQ(ranked[0].top1_ref, 1);
  EXPECT_EQ(ranked[0].top_refs, (std::vector<int>{1, 2, 0}));  // the soft ref is last, below 0.1
  EXPECT_EQ(ranked[0].num_non_finite(), 0u);
  EXPECT_LT(s.at(0, 0), 0.1);
  EXPECT_TRUE(std::isfinite(s.at(0, 0)));
  EXPECT_EQ(ranked[1].top1_ref, 2);  // a row without soft refs is untouched
  EXPECT_DOUBLE_EQ(s.at(1, 0), 0.2);
}

TEST(SoftExclusion, StaysFiniteBesideNonFiniteAndExtremeScores) {
  ScoreMatrix s(1, 4);
  const double nan = std::nan(""), lowest = std::numeric_limits<double>::lowest();
  s.at(0, 0) = 5.0, s.at(0, 1) = nan, s.at(0, 2) = -1e300, s.at(0, 3) = 1.0;
  move_soft_refs_to_bottom(s, {{3}});
  EXPECT_TRUE(std::isfinite(s.at(0, 3)));
  EXPECT_LT(s.at(0, 3), -1e300);
  s.at(0, 2) = lowest;
  s.at(0, 3) = 1.0;
  move_soft_refs_to_bottom(s, {{3}});
  EXPECT_EQ(s.at(0, 3), lowest);  // no finite double below it: ties at the bottom
  EXPECT_EQ(move_soft_refs_to_bottom(s, {}), 0u);
}

}  // namespace
}  // namespace vprbench
