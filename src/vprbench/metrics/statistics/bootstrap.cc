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

namespace {

std::vector<double> bootstrap_values_checked(const ResampledStatistics& statistics,
                                             const std::vector<std::size_t>& indices, std::size_t count) {
  std::vector<double> values = statistics(indices);
  if (values.size() != count)
    throw Error("bootstrap: the statistics returned " + std::to_string(values.size()) + " values, expected " +
                std::to_string(count));
  return values;
}

// Statistic i's finite values over the replicates, sorted (a paired difference passes its own).
std::vector<double> bootstrap_finite_sorted(const std::vector<std::vector<double>>& values, std::size_t i) {
  std::vector<double> finite;
  finite.reserve(values.size());
  for (const auto& replicate : values)
    if (std::isfinite(replicate.at(i))) finite.push_back(replicate[i]);
  std::sort(finite.begin(), finite.end());
  return finite;
}

// min(1, 2 min(#{d <= 0}, #{d >= 0}) / R) on sorted differences; NaN for none.
double bootstrap_two_sided_p(const std::vector<double>& sorted_diffs) {
  if (sorted_diffs.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto at_most_zero =
      static_cast<double>(std::upper_bound(sorted_diffs.begin(), sorted_diffs.end(), 0.0) - sorted_diffs.begin());
  const auto at_least_zero =
      static_cast<double>(sorted_diffs.end() - std::lower_bound(sorted_diffs.begin(), sorted_diffs.end(), 0.0));
  return std::min(1.0, 2.0 * std::min(at_most_zero, at_least_zero) / static_cast<double>(sorted_diffs.size()));
}

ResampledStatistics bootstrap_as_one(const ResampledStatistic& statistic) {
  return [&statistic](const std::vector<std::size_t>& indices) { return std::vector<double>{statistic(indices)}; };
}

}  // namespace

BootstrapReplicates bootstrap_replicates(std::size_t n_queries, const ResampledStatistics& statistics,
                                         std::size_t count, const BootstrapOptions& options) {
  check_bootstrap_options(n_queries, options);
  BootstrapReplicates out;
  out.options = options;
  out.n_queries = n_queries;
  out.estimates = bootstrap_values_checked(statistics, bootstrap_identity(n_queries), count);
  out.values.reserve(options.replicates);
  QueryResampler resampler(n_queries, options.block_length, options.seed);
  for (std::size_t r = 0; r < options.replicates; ++r)
    out.values.push_back(bootstrap_values_checked(statistics, resampler.next(), count));
  return out;
}

BootstrapInterval interval_of(const BootstrapReplicates& replicates, std::size_t i) {
  BootstrapInterval out;
  out.estimate = replicates.estimates.at(i);
  const std::vector<double> values = bootstrap_finite_sorted(replicates.values, i);
  const double alpha = 1.0 - replicates.options.confidence;
  out.lower = bootstrap_quantile(values, alpha / 2.0);
  out.upper = bootstrap_quantile(values, 1.0 - alpha / 2.0);
  out.replicates = values.size();
  return out;
}

PairedBootstrapResult paired_difference_of(const BootstrapReplicates& a, std::size_t i, const BootstrapReplicates& b,
                                           std::size_t j) {
  if (a.n_queries != b.n_queries || a.options.seed != b.options.seed ||
      a.options.block_length != b.options.block_length || a.values.size() != b.values.size())
    throw Error("paired bootstrap: the two sides were not resampled alike (queries, seed, block length, replicates)");
  PairedBootstrapResult out;
  out.estimate = a.estimates.at(i) - b.estimates.at(j);
  std::vector<std::vector<double>> diffs(a.values.size(), std::vector<double>(1));
  for (std::size_t r = 0; r < a.values.size(); ++r) diffs[r][0] = a.values[r].at(i) - b.values[r].at(j);
  const std::vector<double> sorted = bootstrap_finite_sorted(diffs, 0);
  const double alpha = 1.0 - a.options.confidence;
  out.lower = bootstrap_quantile(sorted, alpha / 2.0);
  out.upper = bootstrap_quantile(sorted, 1.0 - alpha / 2.0);
  out.replicates = sorted.size();
  out.p_value = bootstrap_two_sided_p(sorted);
  return out;
}

BootstrapInterval bootstrap_interval(std::size_t n_queries, const ResampledStatistic& statistic,
                                     const BootstrapOptions& options) {
  return interval_of(bootstrap_replicates(n_queries, bootstrap_as_one(statistic), 1, options), 0);
}

PairedBootstrapResult paired_bootstrap_difference(std::size_t n_queries, const ResampledStatistic& statistic_a,
                                                  const ResampledStatistic& statistic_b,
                                                  const BootstrapOptions& options) {
  return paired_difference_of(bootstrap_replicates(n_queries, bootstrap_as_one(statistic_a), 1, options), 0,
                              bootstrap_replicates(n_queries, bootstrap_as_one(statistic_b), 1, options), 0);
}

}  // namespace vprbench::stats
