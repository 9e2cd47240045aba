// McNemar's exact test: hand-worked binomial tails, a normal-approximation check at n = 1e6, and
// scipy.stats.binomtest as the outside reference where /usr/bin/python3 has scipy.
#include "vprbench/metrics/statistics/mcnemar.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"

namespace vprbench::stats {
namespace {

// The tail's log comes from lgamma, so the exact rationals below are met to rounding, not to the bit.
void expect_close_to_rational(double ours, double exact) { EXPECT_NEAR(ours, exact, 1e-13 * exact); }

TEST(McNemar, HandWorkedPValues) {
  // b = 0, c = 5: P[X <= 0] = 1/32, p = 2/32.
  expect_close_to_rational(mcnemar_exact(0, 5).p_value, 0.0625);
  expect_close_to_rational(mcnemar_exact(5, 0).p_value, 0.0625);
  // b = c = 1: P[X <= 1] = 3/4 for n = 2, doubled and capped: 1.
  EXPECT_EQ(mcnemar_exact(1, 1).p_value, 1.0);
  // b = 2, c = 8: P[X <= 2] = (1 + 10 + 45) / 1024, p = 112 / 1024.
  expect_close_to_rational(mcnemar_exact(2, 8).p_value, 112.0 / 1024.0);
  // b = 9, c = 1: (1 + 10) / 1024 doubled.
  expect_close_to_rational(mcnemar_exact(9, 1).p_value, 22.0 / 1024.0);
  // No discordant query: p = 1.
  EXPECT_EQ(mcnemar_exact(0, 0).p_value, 1.0);
  // Far past double range the p-value underflows to 0, never NaN.
  EXPECT_EQ(mcnemar_exact(0, 2000).p_value, 0.0);
}

TEST(McNemar, CountsFromPerQueryOutcomes) {
  // Queries: A right / B wrong at 0..3 (b = 4), both right at 5, both wrong at 4: c = 0, p = 2/16.
  const std::vector<bool> a{true, true, true, true, false, true};
  const std::vector<bool> b{false, false, false, false, false, true};
  const McNemarResult result = mcnemar_exact(a, b);
  EXPECT_EQ(result.b, 4);
  EXPECT_EQ(result.c, 0);
  expect_close_to_rational(result.p_value, 0.125);
  EXPECT_EQ(mcnemar_exact(b, a).c, 4);
  EXPECT_THROW(mcnemar_exact(a, std::vector<bool>{true}), Error);
  EXPECT_THROW(mcnemar_exact(-1, 3), Error);
}

TEST(McNemar, BinomialCdfBothSidesOfTheMode) {
  // n = 10: P[X <= 5] = (1 + 10 + 45 + 120 + 210 + 252) / 1024; P[X <= 7] = 1 - (45 + 10 + 1) / 1024.
  expect_close_to_rational(binomial_cdf_half(5, 10), 638.0 / 1024.0);
  expect_close_to_rational(binomial_cdf_half(7, 10), 968.0 / 1024.0);
  EXPECT_EQ(binomial_cdf_half(10, 10), 1.0);
  EXPECT_DOUBLE_EQ(binomial_cdf_half(0, 0), 1.0);
}

TEST(McNemar, LargeNAgreesWithTheNormalApproximation) {
  // n = 1e6, sd = 500: P[X <= 499000] ~ Phi((499000.5 - 500000) / 500), good to ~1e-3 relative there.
  const double phi = 0.5 * std::erfc(999.5 / 500.0 / std::sqrt(2.0));
  EXPECT_NEAR(binomial_cdf_half(499000, 1000000) / phi, 1.0, 2e-3);
}

// The p-values scipy gives for each (k, n), or an empty vector when scipy is not available.
std::vector<double> mcnemar_scipy_pvalues(const std::vector<std::pair<long, long>>& cases) {
  std::string script = "from scipy.stats import binomtest\n";
  for (const auto& [k, n] : cases) {
    script.append("print(repr(binomtest(").append(std::to_string(k)).append(", ").append(std::to_string(n));
    script.append(", 0.5).pvalue))\n");
  }
  std::string command = "/usr/bin/python3 -c '";
  command.append(script).append("' 2>/dev/null");
  std::vector<double> values;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return values;
  std::string text;
  char buffer[4096];
  for (std::size_t got; (got = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) text.append(buffer, got);
  if (pclose(pipe) != 0) return {};
  std::istringstream lines(text);
  for (double v; lines >> v;) values.push_back(v);
  if (values.size() != cases.size()) return {};
  return values;
}

TEST(McNemar, MatchesScipyBinomtest) {
  const std::vector<std::pair<long, long>> cases{{0, 5},     {3, 20},     {17, 40},         {480, 1000},
                                                 {40, 1000}, {500, 1000}, {499000, 1000000}};
  const std::vector<double> scipy = mcnemar_scipy_pvalues(cases);
  if (scipy.empty()) GTEST_SKIP() << "/usr/bin/python3 with scipy not found; skipping the binomtest cross-check";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto [k, n] = cases[i];
    const double ours = mcnemar_exact(k, n - k).p_value;
    // lgamma of ~1.3e7 carries ~1e-9 absolute error, hence the looser bound at n = 1e6.
    const double tolerance = n > 1000 ? 1e-7 : 1e-9;
    EXPECT_NEAR(ours / scipy[i], 1.0, tolerance)
        << "k = " << k << ", n = " << n << ": ours " << ours << ", scipy " << scipy[i];
  }
}

}  // namespace
}  // namespace vprbench::stats
