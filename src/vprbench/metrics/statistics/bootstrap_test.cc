// The seeded query bootstrap: determinism, the resampling rules (iid and moving-block) against their
// definitions, the percentile rule against numpy.quantile's linear rule, the interval of a mean against
// normal theory, and the paired difference's p-value on constructed extremes.
#include "vprbench/metrics/statistics/bootstrap.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"

namespace vprbench::stats {
namespace {

// n values, each the sum of 4 uniforms on [0, 1) from mt19937_64's raw output: symmetric, near normal.
std::vector<double> bootstrap_test_data(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> data(n);
  for (double& v : data) {
    v = 0.0;
    for (int k = 0; k < 4; ++k) v += static_cast<double>(rng() >> 11) * 0x1.0p-53;
  }
  return data;
}

ResampledStatistic bootstrap_mean_of(const std::vector<double>& data) {
  return [&data](const std::vector<std::size_t>& indices) {
    double sum = 0.0;
    for (std::size_t i : indices) sum += data[i];
    return sum / static_cast<double>(indices.size());
  };
}

TEST(Bootstrap, SameSeedSameIntervalOtherSeedOther) {
  const std::vector<double> data = bootstrap_test_data(50, 7);
  BootstrapOptions options;
  options.replicates = 200;
  options.seed = 42;
  const BootstrapInterval first = bootstrap_interval(data.size(), bootstrap_mean_of(data), options);
  const BootstrapInterval again = bootstrap_interval(data.size(), bootstrap_mean_of(data), options);
  EXPECT_EQ(first.estimate, again.estimate);
  EXPECT_EQ(first.lower, again.lower);
  EXPECT_EQ(first.upper, again.upper);
  EXPECT_EQ(first.replicates, 200u);
  options.seed = 43;
  const BootstrapInterval other = bootstrap_interval(data.size(), bootstrap_mean_of(data), options);
  EXPECT_EQ(other.estimate, first.estimate);  // the original sample does not depend on the seed
  EXPECT_NE(other.lower, first.lower);
  EXPECT_NE(other.upper, first.upper);
  EXPECT_LT(first.lower, first.estimate);
  EXPECT_GT(first.upper, first.estimate);
}

TEST(Bootstrap, IidResamplesFollowTheRejectionRule) {
  // Re-derived from the definition: uniform in [0, n) from raw 64-bit draws, rejecting raw < 2^64 mod n.
  const std::size_t n = 37;
  QueryResampler resampler(n, 1, 99);
  std::mt19937_64 rng(99);
  const std::uint64_t reject_below = (~std::uint64_t{0} % n + 1) % n;  // 2^64 mod n
  for (int replicate = 0; replicate < 5; ++replicate) {
    const std::vector<std::size_t> indices = resampler.next();
    ASSERT_EQ(indices.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint64_t raw = rng();
      while (raw < reject_below) raw = rng();
      EXPECT_EQ(indices[i], raw % n);
    }
  }
}

TEST(Bootstrap, MovingBlocksAreConsecutiveRunsCutToN) {
  // n = 10, L = 3: four blocks with starts in 0..7, the last cut to one index.
  QueryResampler resampler(10, 3, 5);
  for (int replicate = 0; replicate < 20; ++replicate) {
    const std::vector<std::size_t> indices = resampler.next();
    ASSERT_EQ(indices.size(), 10u);
    for (std::size_t block = 0; block < 4; ++block) {
      EXPECT_LE(indices[3 * block], 7u);
      for (std::size_t k = 1; k < 3 && 3 * block + k < 10; ++k) {
        EXPECT_EQ(indices[3 * block + k], indices[3 * block] + k);
      }
    }
  }
}

TEST(Bootstrap, BlockOfAllQueriesReturnsTheSample) {
  const std::vector<double> data = bootstrap_test_data(30, 3);
  std::vector<std::size_t> identity(30);
  std::iota(identity.begin(), identity.end(), std::size_t{0});
  QueryResampler resampler(30, 30, 1);
  EXPECT_EQ(resampler.next(), identity);
  QueryResampler longer(30, 500, 1);  // clamped to n
  EXPECT_EQ(longer.next(), identity);
  BootstrapOptions options;
  options.replicates = 50;
  options.block_length = 30;
  const BootstrapInterval interval = bootstrap_interval(data.size(), bootstrap_mean_of(data), options);
  EXPECT_EQ(interval.lower, interval.estimate);
  EXPECT_EQ(interval.upper, interval.estimate);
}

TEST(Bootstrap, BlockLengthOneIsTheIidPath) {
  const std::vector<double> data = bootstrap_test_data(60, 11);
  BootstrapOptions iid;
  iid.replicates = 300;
  iid.seed = 8;
  BootstrapOptions blocks = iid;
  blocks.block_length = 1;
  const BootstrapInterval a = bootstrap_interval(data.size(), bootstrap_mean_of(data), iid);
  const BootstrapInterval b = bootstrap_interval(data.size(), bootstrap_mean_of(data), blocks);
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
  // A longer block on positively correlated data widens the interval: a slow trend, as along a traversal.
  std::vector<double> trend(200);
  for (std::size_t i = 0; i < trend.size(); ++i)
    trend[i] = std::sin(static_cast<double>(i) / 15.0) + data[i % 60] * 0.1;
  BootstrapOptions long_blocks = iid;
  long_blocks.block_length = 20;
  const BootstrapInterval narrow = bootstrap_interval(trend.size(), bootstrap_mean_of(trend), iid);
  const BootstrapInterval wide = bootstrap_interval(trend.size(), bootstrap_mean_of(trend), long_blocks);
  EXPECT_GT(wide.upper - wide.lower, 1.5 * (narrow.upper - narrow.lower));
}

TEST(Bootstrap, PercentilesUseNumpysLinearRule) {
  // The statistic counts its calls: 0 for the original sample, then 1..R for the replicates.
  auto counter = [] {
    return [calls = 0](const std::vector<std::size_t>&) mutable { return static_cast<double>(calls++); };
  };
  BootstrapOptions options;
  options.replicates = 101;
  options.confidence = 0.9;
  // np.quantile(np.arange(1, 102), [0.05, 0.95]) = [6, 96].
  BootstrapInterval interval = bootstrap_interval(4, counter(), options);
  EXPECT_EQ(interval.estimate, 0.0);
  EXPECT_DOUBLE_EQ(interval.lower, 6.0);
  EXPECT_DOUBLE_EQ(interval.upper, 96.0);
  // np.quantile(np.arange(1, 11), [0.025, 0.975]) = [1.225, 9.775].
  options.replicates = 10;
  options.confidence = 0.95;
  interval = bootstrap_interval(4, counter(), options);
  EXPECT_NEAR(interval.lower, 1.225, 1e-12);
  EXPECT_NEAR(interval.upper, 9.775, 1e-12);
}

TEST(Bootstrap, IntervalOfAMeanMatchesNormalTheory) {
  const std::size_t n = 400;
  const std::vector<double> data = bootstrap_test_data(n, 2026);
  const double mean = std::accumulate(data.begin(), data.end(), 0.0) / static_cast<double>(n);
  double squares = 0.0;
  for (double v : data) squares += (v - mean) * (v - mean);
  // The bootstrap's standard error is the plug-in one, s_n / sqrt(n) with s_n dividing by n.
  const double se = std::sqrt(squares / static_cast<double>(n)) / std::sqrt(static_cast<double>(n));
  BootstrapOptions options;
  options.replicates = 4000;
  options.seed = 1;
  const BootstrapInterval interval = bootstrap_interval(n, bootstrap_mean_of(data), options);
  EXPECT_DOUBLE_EQ(interval.estimate, mean);
  // A 2.5% percentile of 4000 replicates has Monte Carlo sd ~ sqrt(.025 * .975 / 4000) / phi(1.96) = 0.042 se;
  // 0.15 se is ~3.5 of those.
  EXPECT_NEAR(interval.lower, mean - 1.959964 * se, 0.15 * se);
  EXPECT_NEAR(interval.upper, mean + 1.959964 * se, 0.15 * se);
}

// An outside implementation of the same draws: std::mt19937_64 written out in Python from its definition
// (C++ [rand.eng.mers]; the script checks the standard's own test value first), the rejection rule and the
// moving blocks as bootstrap.h states them, and numpy for the means and quantiles. Prints "lower upper" per
// block length, or nothing when numpy is missing.
const char* const kBootstrapNumpyScript = R"PY(
import sys
import numpy as np
M = (1 << 64) - 1
class MT64:
    def __init__(self, seed):
        self.mt = [seed & M]
        for i in range(1, 312):
            p = self.mt[-1]
            self.mt.append((6364136223846793005 * (p ^ (p >> 62)) + i) & M)
        self.i = 312
    def __call__(self):
        if self.i >= 312:
            mt = self.mt
            for k in range(312):
                x = (mt[k] & 0xFFFFFFFF80000000) | (mt[(k + 1) % 312] & 0x7FFFFFFF)
                mt[k] = mt[(k + 156) % 312] ^ (x >> 1) ^ (0xB5026F5AA96619E9 if x & 1 else 0)
            self.i = 0
        y = self.mt[self.i]; self.i += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        y ^= y >> 43
        return y & M
g = MT64(5489)
for _ in range(9999): g()
assert g() == 9981545732273789042, "mt19937_64 re-implementation is wrong"
data = np.array([float(v) for v in sys.argv[1].split()])
n, seed, replicates = len(data), int(sys.argv[2]), int(sys.argv[3])
for block in [int(b) for b in sys.argv[4].split()]:
    rng = MT64(seed)
    def below(bound):
        reject = ((1 << 64) - bound) % bound
        raw = rng()
        while raw < reject: raw = rng()
        return raw % bound
    means = []
    for _ in range(replicates):
        idx = []
        while len(idx) < n:
            s = below(n - block + 1)
            idx.extend(range(s, s + block))
        means.append(data[idx[:n]].mean())
    lo, hi = np.quantile(np.array(means), [0.025, 0.975])
    print(repr(float(lo)), repr(float(hi)))
)PY";

TEST(Bootstrap, EqualsANumpyReimplementationSeededTheSameWay) {
  const std::vector<double> data = bootstrap_test_data(80, 11);
  const std::vector<std::size_t> blocks{1, 4};
  std::ostringstream values;
  values.precision(17);
  for (const double v : data) values << v << ' ';
  const std::string script_file = ::testing::TempDir() + "vprbench_bootstrap_check.py";
  if (FILE* f = std::fopen(script_file.c_str(), "w")) {
    std::fputs(kBootstrapNumpyScript, f);
    std::fclose(f);
  }
  const std::string command = std::string("/usr/bin/python3 ")
                                  .append(script_file)
                                  .append(" '")
                                  .append(values.str())
                                  .append("' 99 400 '1 4' 2>&1");
  std::string text;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[4096];
    for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, got);
    if (pclose(pipe) != 0 && text.find("No module named") != std::string::npos) text.clear();
  }
  if (text.empty()) GTEST_SKIP() << "/usr/bin/python3 with numpy not found; skipping the numpy cross-check";
  std::istringstream lines(text);
  for (const std::size_t block : blocks) {
    double lower = 0, upper = 0;
    ASSERT_TRUE(lines >> lower >> upper) << "the script printed: " << text;
    BootstrapOptions options;
    options.replicates = 400;
    options.seed = 99;
    options.block_length = block;
    const BootstrapInterval ours = bootstrap_interval(data.size(), bootstrap_mean_of(data), options);
    // The same draws: only the summation order of the means differs (numpy sums pairwise).
    EXPECT_NEAR(ours.lower, lower, 1e-12) << "block " << block;
    EXPECT_NEAR(ours.upper, upper, 1e-12) << "block " << block;
  }
}

TEST(Bootstrap, NonFiniteReplicatesAreDropped) {
  // NaN whenever the resample holds query 0: a resample of 5 misses it with probability (4/5)^5 = 0.328.
  auto without_zero = [](const std::vector<std::size_t>& indices) {
    for (std::size_t i : indices) {
      if (i == 0) return std::nan("");
    }
    return 1.0;
  };
  BootstrapOptions options;
  options.replicates = 1000;
  const BootstrapInterval interval = bootstrap_interval(5, without_zero, options);
  EXPECT_GT(interval.replicates, 250u);
  EXPECT_LT(interval.replicates, 400u);
  EXPECT_EQ(interval.lower, 1.0);
  const BootstrapInterval none = bootstrap_interval(
      5, [](const std::vector<std::size_t>&) { return std::nan(""); }, options);
  EXPECT_EQ(none.replicates, 0u);
  EXPECT_TRUE(std::isnan(none.lower));
  EXPECT_TRUE(std::isnan(none.upper));
}

TEST(Bootstrap, PairedDifferenceOnConstructedExtremes) {
  const std::vector<double> data = bootstrap_test_data(80, 4);
  const ResampledStatistic a = bootstrap_mean_of(data);
  BootstrapOptions options;
  options.replicates = 500;
  options.seed = 17;
  // The same statistic: every difference is 0, so the interval is [0, 0] and p = 1.
  PairedBootstrapResult same = paired_bootstrap_difference(data.size(), a, a, options);
  EXPECT_EQ(same.estimate, 0.0);
  EXPECT_EQ(same.lower, 0.0);
  EXPECT_EQ(same.upper, 0.0);
  EXPECT_EQ(same.p_value, 1.0);
  // A shifted by +1 on every resample: no replicate <= 0, so p = 0.
  auto shifted = [&a](const std::vector<std::size_t>& indices) { return a(indices) + 1.0; };
  PairedBootstrapResult shift = paired_bootstrap_difference(data.size(), shifted, a, options);
  EXPECT_NEAR(shift.estimate, 1.0, 1e-12);
  EXPECT_NEAR(shift.lower, 1.0, 1e-12);
  EXPECT_NEAR(shift.upper, 1.0, 1e-12);
  EXPECT_EQ(shift.p_value, 0.0);
  // Against a constant b, the difference sees the same resamples as the plain interval of a.
  auto zero = [](const std::vector<std::size_t>&) { return 0.0; };
  const PairedBootstrapResult versus_zero = paired_bootstrap_difference(data.size(), a, zero, options);
  const BootstrapInterval plain = bootstrap_interval(data.size(), a, options);
  EXPECT_EQ(versus_zero.lower, plain.lower);
  EXPECT_EQ(versus_zero.upper, plain.upper);
  EXPECT_EQ(versus_zero.replicates, 500u);
  // Against the original mean as a constant: the difference is mean(resample) - mean, symmetric about 0
  // here, so about half the replicates fall on each side and p is far from significance.
  const double mean = plain.estimate;
  auto centred = [mean](const std::vector<std::size_t>&) { return mean; };
  const PairedBootstrapResult balanced = paired_bootstrap_difference(data.size(), a, centred, options);
  EXPECT_GT(balanced.p_value, 0.5);
}

TEST(Bootstrap, BadOptionsThrow) {
  auto one = [](const std::vector<std::size_t>&) { return 1.0; };
  BootstrapOptions options;
  EXPECT_THROW(bootstrap_interval(0, one, options), Error);
  options.replicates = 0;
  EXPECT_THROW(bootstrap_interval(5, one, options), Error);
  options = BootstrapOptions{};
  options.block_length = 0;
  EXPECT_THROW(bootstrap_interval(5, one, options), Error);
  options = BootstrapOptions{};
  options.confidence = 1.0;
  EXPECT_THROW(paired_bootstrap_difference(5, one, one, options), Error);
  EXPECT_THROW(QueryResampler(0, 1, 0), Error);
}

}  // namespace
}  // namespace vprbench::stats
