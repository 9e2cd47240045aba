#pragma once
// A seeded bootstrap over queries: resample the query indices, recompute a statistic (AUC-PR, R@N, a mean
// of per-query values...) on each resample, and read an interval off the replicate distribution.
//
// Resampling (n queries, block length L, clamped to n):
//   L = 1: iid, n indices drawn uniformly from {0..n-1} with replacement.
//   L > 1: moving-block bootstrap (Kuensch 1989), for traversal datasets where neighbouring queries are
//          correlated: block starts s drawn uniformly from {0..n-L}, each contributing s, s+1, ..., s+L-1,
//          concatenated and cut to n indices. L = 1 is the same rule, so the two paths give identical draws.
// Percentile interval at confidence 1 - alpha over the R finite replicate values t*_1..t*_R:
//   lower = Q(alpha / 2), upper = Q(1 - alpha / 2), Q = linear interpolation between order statistics
//   (numpy.quantile's default): h = (R - 1) q, Q = t*_(floor h) + (h - floor h) (t*_(floor h + 1) - t*_(floor h)).
// Replicates where the statistic is not finite (e.g. a resample without positives) are dropped; `replicates`
// reports how many were used, and the interval (and the paired p-value) is NaN when none was.
// Paired bootstrap difference: statistics a and b are evaluated on the same resamples, d* = a* - b*; the
// interval is the percentile interval of d*, and the two-sided p-value for H0 "no difference" is
//   p = min(1, 2 min(#{d* <= 0}, #{d* >= 0}) / R),
// the percentile-interval inversion: p < alpha exactly when 0 lies outside the (1 - alpha) interval
// (up to interpolation). All-zero differences give p = 1.
// Determinism: indices come from std::mt19937_64's raw output with rejection sampling, never from a standard
// library distribution (implementation-defined), so a seed gives the same intervals with any library.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace vprbench::stats {

struct BootstrapOptions {
  std::size_t replicates = 1000;
  std::uint64_t seed = 0;
  double confidence = 0.95;      // in (0, 1)
  std::size_t block_length = 1;  // 1 = iid; > 1 = moving-block; clamped to the number of queries
};

struct BootstrapInterval {
  double estimate = 0.0;  // the statistic on the original sample (indices 0..n-1)
  double lower = 0.0;
  double upper = 0.0;
  std::size_t replicates = 0;  // finite replicates used
};

struct PairedBootstrapResult {
  double estimate = 0.0;  // a - b on the original sample
  double lower = 0.0;
  double upper = 0.0;
  double p_value = 1.0;
  std::size_t replicates = 0;
};

// The statistic sees the resampled query indices (a multiset of 0..n-1, size n) and returns a value.
using ResampledStatistic = std::function<double(const std::vector<std::size_t>& resampled_indices)>;

// Draws the resamples; exposed so callers (and tests) can see exactly which indices a seed gives.
class QueryResampler {
 public:
  // Throws vprbench::Error when n_queries or block_length is 0.
  QueryResampler(std::size_t n_queries, std::size_t block_length, std::uint64_t seed);
  // The next resample: n_queries indices.
  const std::vector<std::size_t>& next();

 private:
  std::uint64_t uniform_below(std::uint64_t bound);  // uniform in [0, bound), bound >= 1

  std::size_t n_;
  std::size_t block_;
  std::mt19937_64 rng_;
  std::vector<std::size_t> indices_;
};

// Several statistics at once, sharing every resample (e.g. AUC-PR, R@N and mAP of one technique): one value
// per statistic, always the same number of them.
using ResampledStatistics = std::function<std::vector<double>(const std::vector<std::size_t>& resampled_indices)>;

// The statistics on the original sample and on every resample, kept so that intervals and paired differences
// are read off the same draws. Two techniques evaluated on the same queries with the same options see the same
// resamples (the draws depend on n, block length, seed and replicates only), so their replicate values pair up.
struct BootstrapReplicates {
  BootstrapOptions options;
  std::size_t n_queries = 0;
  std::vector<double> estimates;            // [statistic]
  std::vector<std::vector<double>> values;  // [replicate][statistic]; non-finite values kept as they came
};

// Throws vprbench::Error when n_queries, replicates or block_length is 0, when confidence is not in (0, 1), or
// when the statistics do not return `count` values.
BootstrapReplicates bootstrap_replicates(std::size_t n_queries, const ResampledStatistics& statistics,
                                         std::size_t count, const BootstrapOptions& options);

// Statistic `i`'s percentile interval over its finite replicate values.
BootstrapInterval interval_of(const BootstrapReplicates& replicates, std::size_t i);

// Statistic `i` of a minus statistic `j` of b, replicate by replicate. Throws vprbench::Error when a and b were
// not drawn alike (different n, seed, block length or number of replicates).
PairedBootstrapResult paired_difference_of(const BootstrapReplicates& a, std::size_t i, const BootstrapReplicates& b,
                                           std::size_t j);

// Throws vprbench::Error when n_queries, replicates or block_length is 0, or confidence is not in (0, 1).
BootstrapInterval bootstrap_interval(std::size_t n_queries, const ResampledStatistic& statistic,
                                     const BootstrapOptions& options);

PairedBootstrapResult paired_bootstrap_difference(std::size_t n_queries, const ResampledStatistic& statistic_a,
                                                  const ResampledStatistic& statistic_b,
                                                  const BootstrapOptions& options);

}  // namespace vprbench::stats
