// numpy-compatible summation and sklearn.metrics.auc on small hand cases; bit-level agreement with numpy
// on long arrays is checked in metrics_sklearn_test.cc where /usr/bin/python3 is available.
#include "vprbench/metrics/numeric.h"

#include <vector>

#include <gtest/gtest.h>

namespace vprbench::metrics_detail {
namespace {

TEST(NumpySum, SmallAndBlockedSums) {
  EXPECT_EQ(numpy_sum(std::vector<double>{}), 0.0);
  EXPECT_EQ(numpy_sum(std::vector<double>{1, 2, 3}), 6.0);
  std::vector<double> ones(1000, 0.5);
  EXPECT_EQ(numpy_sum(ones), 500.0);
  // numpy's 8 accumulators: lane 0 loses its 1.0 next to 1e16 (ulp 2), lanes 1-7 hold 2.0 each, so the
  // result is 1e16 + 14, where a left-to-right sum gives 1e16 (numpy 1.24 prints 1e16 + 14 too).
  std::vector<double> values(16, 1.0);
  values[0] = 1e16;
  EXPECT_EQ(numpy_sum(values) - 1e16, 14.0);
}

TEST(SklearnAuc, IncreasingAndDecreasingX) {
  EXPECT_DOUBLE_EQ(sklearn_auc(std::vector<double>{0, 0.5, 1}, std::vector<double>{0, 1, 1}), 0.75);
  EXPECT_DOUBLE_EQ(sklearn_auc(std::vector<double>{1, 0.5, 0}, std::vector<double>{1, 1, 0}), 0.75);
  EXPECT_EQ(sklearn_auc(std::vector<double>{0.3}, std::vector<double>{1}), 0.0);
}

}  // namespace
}  // namespace vprbench::metrics_detail
