// Holm-Bonferroni on hand-worked families.
#include "vprbench/metrics/statistics/holm.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"

namespace vprbench::stats {
namespace {

TEST(Holm, HandWorkedStepDown) {
  // p = {0.01, 0.04, 0.03, 0.005}, m = 4. Sorted: 0.005 (#3), 0.01 (#0), 0.03 (#2), 0.04 (#1);
  // times 4, 3, 2, 1: 0.02, 0.03, 0.06, 0.04; running max: 0.02, 0.03, 0.06, 0.06.
  const std::vector<double> adjusted = holm_adjust(std::vector<double>{0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_NEAR(adjusted[0], 0.03, 1e-15);
  EXPECT_NEAR(adjusted[1], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[2], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[3], 0.02, 1e-15);
}

TEST(Holm, CappedAtOneAndMonotone) {
  // {0.5, 0.6}: 2 * 0.5 = 1.0, then max(1.0, 0.6) = 1.0.
  EXPECT_EQ(holm_adjust(std::vector<double>{0.6, 0.5}), (std::vector<double>{1.0, 1.0}));
  // {0.3, 0.4, 0.2}: sorted 0.2, 0.3, 0.4 times 3, 2, 1: 0.6, 0.6, 0.4 -> running max 0.6, 0.6, 0.6.
  const std::vector<double> adjusted = holm_adjust(std::vector<double>{0.3, 0.4, 0.2});
  for (double p : adjusted) EXPECT_NEAR(p, 0.6, 1e-15);
  // One test: unchanged.
  EXPECT_EQ(holm_adjust(std::vector<double>{0.04}), (std::vector<double>{0.04}));
  EXPECT_TRUE(holm_adjust(std::vector<double>{}).empty());
}

TEST(Holm, BadPValuesThrow) {
  EXPECT_THROW(holm_adjust(std::vector<double>{0.1, 1.5}), Error);
  EXPECT_THROW(holm_adjust(std::vector<double>{-0.1}), Error);
  EXPECT_THROW(holm_adjust(std::vector<double>{std::nan("")}), Error);
}

}  // namespace
}  // namespace vprbench::stats
