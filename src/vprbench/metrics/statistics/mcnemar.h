#pragma once
// McNemar's exact test on paired per-query outcomes (e.g. top-1 correct for technique A and B on the same
// queries). Only the discordant queries carry information:
//   b = #queries A right and B wrong, c = #queries A wrong and B right, n = b + c.
// Under H0 (both equally good) b ~ Binomial(n, 1/2), and the two-sided exact p-value is
//   p = min(1, 2 * P[X <= min(b, c)]),  X ~ Binomial(n, 1/2),
// with p = 1 when n = 0. This equals scipy.stats.binomtest(min(b, c), n, 0.5).pvalue (the distribution is
// symmetric, so scipy's "as likely or less likely" two-sided rule gives the doubled tail).
// The tail is summed in linear space relative to its largest term, whose logarithm comes from lgamma, so
// it neither underflows nor loses precision for n up to 1e6 and beyond.
#include <cstdint>
#include <vector>

namespace vprbench::stats {

struct McNemarResult {
  std::int64_t b = 0;    // A right, B wrong
  std::int64_t c = 0;    // A wrong, B right
  double p_value = 1.0;  // two-sided exact
};

// P[X <= k] for X ~ Binomial(n, 1/2); 0 <= k, n (k >= n gives 1). Throws vprbench::Error for negatives.
double binomial_cdf_half(std::int64_t k, std::int64_t n);

// The test from the discordant counts. Throws vprbench::Error when b or c is negative.
McNemarResult mcnemar_exact(std::int64_t b, std::int64_t c);

// The test from the per-query outcomes of A and B (same queries, same order). Throws vprbench::Error when
// the lengths differ.
McNemarResult mcnemar_exact(const std::vector<bool>& a_correct, const std::vector<bool>& b_correct);

}  // namespace vprbench::stats
