// True-positive gaps, worked by hand.
#include "vprbench/metrics/trajectory.h"

#include <gtest/gtest.h>

namespace vprbench::metrics_detail {
namespace {

TEST(Trajectory, VprBenchStartsAsIfQueryZeroWereCorrect) {
  // Correct at 2, 4, 5, 9: the original measures the first gap from query 0.
  const std::vector<bool> correct{false, false, true, false, true, true, false, false, false, true};
  const auto vprbench = compute_tp_trajectory(correct, Protocol::kVprBench);
  EXPECT_EQ(vprbench.gaps, (std::vector<int>{2, 2, 1, 4}));
  EXPECT_EQ(vprbench.histogram, (std::map<int, int>{{1, 1}, {2, 2}, {4, 1}}));
  const auto standard = compute_tp_trajectory(correct, Protocol::kStandard);
  EXPECT_EQ(standard.gaps, (std::vector<int>{2, 1, 4}));
  EXPECT_TRUE(standard.note.empty());
}

TEST(Trajectory, QueryZeroCorrectGivesNoExtraGap) {
  const std::vector<bool> correct{true, false, true};
  EXPECT_EQ(compute_tp_trajectory(correct, Protocol::kVprBench).gaps, (std::vector<int>{2}));
  EXPECT_EQ(compute_tp_trajectory(correct, Protocol::kStandard).gaps, (std::vector<int>{2}));
}

TEST(Trajectory, TooFewHitsIsANoteNotACrash) {
  const auto none = compute_tp_trajectory({false, false}, Protocol::kVprBench);
  EXPECT_TRUE(none.gaps.empty());
  EXPECT_FALSE(none.note.empty());
  const auto one = compute_tp_trajectory({false, true}, Protocol::kStandard);
  EXPECT_TRUE(one.gaps.empty());
  EXPECT_FALSE(one.note.empty());
  EXPECT_EQ(compute_tp_trajectory({false, true}, Protocol::kVprBench).gaps, (std::vector<int>{1}));
  EXPECT_TRUE(compute_tp_trajectory({}, Protocol::kVprBench).gaps.empty());
}

}  // namespace
}  // namespace vprbench::metrics_detail
