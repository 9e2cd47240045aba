// Kendall's tau-b on hand-worked cases; the pair counts are written out in the comments.
#include "vprbench/metrics/statistics/kendall_tau.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"

namespace vprbench::stats {
namespace {

TEST(KendallTau, IdenticalAndReversedOrders) {
  const std::vector<double> x{0.9, 0.7, 0.5, 0.3, 0.1};
  EXPECT_DOUBLE_EQ(kendall_tau_b(x, x), 1.0);
  // Only the order matters: a monotone transform of x ranks the same way.
  EXPECT_DOUBLE_EQ(kendall_tau_b(x, std::vector<double>{90, 70, 50, 30, 10}), 1.0);
  EXPECT_DOUBLE_EQ(kendall_tau_b(x, std::vector<double>{1, 2, 3, 4, 5}), -1.0);
}

TEST(KendallTau, OneSwapWithoutTies) {
  // y swaps the last two of four: of the 6 pairs, 5 concordant and 1 discordant: (5 - 1) / 6 = 2/3.
  EXPECT_DOUBLE_EQ(kendall_tau_b(std::vector<double>{1, 2, 3, 4}, std::vector<double>{1, 2, 4, 3}), 2.0 / 3.0);
}

TEST(KendallTau, WorkedCaseWithTies) {
  // x = {1, 2, 2, 3}, y = {1, 3, 2, 2}. Pairs:
  //   (0,1) C, (0,2) C, (0,3) C, (1,2) tied in x, (1,3) D (x up, y down), (2,3) tied in y.
  // n_c = 3, n_d = 1, n_0 = 6, n_1 = 1, n_2 = 1: tau_b = 2 / sqrt(5 * 5) = 0.4.
  EXPECT_DOUBLE_EQ(kendall_tau_b(std::vector<double>{1, 2, 2, 3}, std::vector<double>{1, 3, 2, 2}), 0.4);
  // A pair tied in both counts in n_1 and n_2: x = y = {1, 1, 2}: n_c = 2, n_d = 0, n_0 = 3, n_1 = n_2 = 1,
  // tau_b = 2 / sqrt(2 * 2) = 1 (tau-a would give 2/3).
  EXPECT_DOUBLE_EQ(kendall_tau_b(std::vector<double>{1, 1, 2}, std::vector<double>{1, 1, 2}), 1.0);
  // x = {1, 1, 2, 2}, y = {1, 2, 3, 4}: pairs (0,1) and (2,3) tied in x, the other 4 concordant:
  // n_c = 4, n_d = 0, n_1 = 2, n_2 = 0: tau_b = 4 / sqrt(4 * 6) = 0.8164965809...
  EXPECT_NEAR(kendall_tau_b(std::vector<double>{1, 1, 2, 2}, std::vector<double>{1, 2, 3, 4}), 4.0 / std::sqrt(24.0),
              1e-15);
}

TEST(KendallTau, AllTiedIsNaN) {
  EXPECT_TRUE(std::isnan(kendall_tau_b(std::vector<double>{2, 2, 2}, std::vector<double>{1, 2, 3})));
  EXPECT_TRUE(std::isnan(kendall_tau_b(std::vector<double>{1, 2, 3}, std::vector<double>{5, 5, 5})));
}

TEST(KendallTau, BadInputThrows) {
  EXPECT_THROW(kendall_tau_b(std::vector<double>{1, 2, 3}, std::vector<double>{1, 2}), Error);
  EXPECT_THROW(kendall_tau_b(std::vector<double>{1}, std::vector<double>{1}), Error);
  EXPECT_THROW(kendall_tau_b(std::vector<double>{}, std::vector<double>{}), Error);
  EXPECT_THROW(kendall_tau_b(std::vector<double>{1, std::nan("")}, std::vector<double>{1, 2}), Error);
}

}  // namespace
}  // namespace vprbench::stats
