#include "vprbench/metrics/statistics/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "vprbench/core/error.h"

namespace vprbench::stats {

namespace {

void check_bootstrap_options(std::size_t n_queries, const BootstrapOptions& options) {
  if (n_queries == 0) throw Error("bootstrap: needs at least one query");
  if (options.replicates == 0) throw Error("bootstrap: replicates must be >= 1");
  if (options.block_length == 0) throw Error("bootstrap: block length must be >= 1");
  if (!(options.confidence > 0.0 && options.confidence < 1.0)) {
    throw Error(
        std::string("bootstrap: confidence must be in (0, 1), got ").append(std::to_string(options.confidence)));
  }
}

// numpy.quantile's default (linear) on sorted values; NaN for none.
double bootstrap_quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = static_cast<double>(sorted.size() - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

std::vector<std::size_t> bootstrap_identity(std::size_t n) {
  std::vector<std::size_t> indices(n);
  std::iota(indices.begin(), indices.end(), std::size_t{0});
  return indices;
}

}  // namespace

QueryResampler::QueryResampler(std::size_t n_queries, std::size_t block_length, std::uint64_t seed)
    : n_(n_queries), block_(std::min(block_length, n_queries)), rng_(seed) {
  if (n_queries == 0) throw Error("bootstrap: needs at least one query");
  if (block_length == 0) throw Error("bootstrap: block length must be >= 1");
  indices_.reserve(n_ + block_);
}

std::uint64_t QueryResampler::uniform_below(std::uint64_t bound) {
  // Reject the lowest (2^64 mod bound) raw values so that every residue is equally likely.
  const std::uint64_t reject_below = (0 - bound) % bound;
  std::uint64_t raw = rng_();
  while (raw < reject_below) raw = rng_();
  return raw % bound;
}

const std::vector<std::size_t>& QueryResampler::next() {
  indices_.clear();
  const std::uint64_t starts = static_cast<std::uint64_t>(n_ - block_ + 1);
  while (indices_.size() < n_) {
    const auto start = static_cast<std::size_t>(uniform_below(starts));
    for (std::size_t k = 0; k < block_; ++k) indices_.push_back(start + k);
  }
  indices_.resize(n_);
  return indices_;
}

BootstrapInterval bootstrap_interval(std::size_t n_queries, const ResampledStatistic& statistic,
                                     const BootstrapOptions& options) {
  check_bootstrap_options(n_queries, options);
  BootstrapInterval result;
  result.estimate = statistic(bootstrap_identity(n_queries));
  QueryResampler resampler(n_queries, options.block_length, options.seed);
  std::vector<double> values;
  values.reserve(options.replicates);
  for (std::size_t r = 0; r < options.replicates; ++r) {
    const double value = statistic(resampler.next());
    if (std::isfinite(value)) values.push_back(value);
  }
  std::sort(values.begin(), values.end());
  const double alpha = 1.0 - options.confidence;
  result.lower = bootstrap_quantile(values, alpha / 2.0);
  result.upper = bootstrap_quantile(values, 1.0 - alpha / 2.0);
  result.replicates = values.size();
  return result;
}

PairedBootstrapResult paired_bootstrap_difference(std::size_t n_queries, const ResampledStatistic& statistic_a,
                                                  const ResampledStatistic& statistic_b,
                                                  const BootstrapOptions& options) {
  check_bootstrap_options(n_queries, options);
  PairedBootstrapResult result;
  const std::vector<std::size_t> all = bootstrap_identity(n_queries);
  result.estimate = statistic_a(all) - statistic_b(all);
  QueryResampler resampler(n_queries, options.block_length, options.seed);
  std::vector<double> diffs;
  diffs.reserve(options.replicates);
  for (std::size_t r = 0; r < options.replicates; ++r) {
    const std::vector<std::size_t>& indices = resampler.next();
    const double diff = statistic_a(indices) - statistic_b(indices);
    if (std::isfinite(diff)) diffs.push_back(diff);
  }
  std::sort(diffs.begin(), diffs.end());
  const double alpha = 1.0 - options.confidence;
  result.lower = bootstrap_quantile(diffs, alpha / 2.0);
  result.upper = bootstrap_quantile(diffs, 1.0 - alpha / 2.0);
  result.replicates = diffs.size();
  if (diffs.empty()) {
    result.p_value = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  const auto at_most_zero = static_cast<double>(std::upper_bound(diffs.begin(), diffs.end(), 0.0) - diffs.begin());
  const auto at_least_zero = static_cast<double>(diffs.end() - std::lower_bound(diffs.begin(), diffs.end(), 0.0));
  result.p_value = std::min(1.0, 2.0 * std::min(at_most_zero, at_least_zero) / static_cast<double>(diffs.size()));
  return result;
}

}  // namespace vprbench::stats
