#include "vprbench/metrics/statistics/mcnemar.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "vprbench/core/error.h"

namespace vprbench::stats {

double binomial_cdf_half(std::int64_t k, std::int64_t n) {
  if (k < 0 || n < 0) throw Error("mcnemar: binomial CDF needs k >= 0 and n >= 0");
  if (k >= n) return 1.0;
  const double nd = static_cast<double>(n);
  // Start from the term of the tail closest to the mode and walk down with
  // pmf(i - 1) = pmf(i) * i / (n - i + 1); past the mode (k > n/2) the walk is mirrored through
  // P[X <= k] = 1 - P[X <= n - k - 1], so every ratio is <= 1 and the sum is dominated by its first terms.
  const bool upper = 2 * k > n;
  const std::int64_t top = upper ? n - k - 1 : k;
  const double top_d = static_cast<double>(top);
  const double log_top =
      std::lgamma(nd + 1.0) - std::lgamma(top_d + 1.0) - std::lgamma(nd - top_d + 1.0) - nd * std::log(2.0);
  double relative_sum = 0.0, term = 1.0;
  for (std::int64_t i = top; i >= 0; --i) {
    relative_sum += term;
    term *= static_cast<double>(i) / (nd - static_cast<double>(i) + 1.0);
    if (term < relative_sum * 1e-18) break;  // the rest cannot change the double any more
  }
  const double tail = std::exp(log_top + std::log(relative_sum));
  return upper ? 1.0 - tail : std::min(1.0, tail);
}

McNemarResult mcnemar_exact(std::int64_t b, std::int64_t c) {
  if (b < 0 || c < 0) throw Error("mcnemar: discordant counts must be >= 0");
  McNemarResult result;
  result.b = b;
  result.c = c;
  if (b + c == 0) return result;  // no discordant query: no evidence either way
  result.p_value = std::min(1.0, 2.0 * binomial_cdf_half(std::min(b, c), b + c));
  return result;
}

McNemarResult mcnemar_exact(const std::vector<bool>& a_correct, const std::vector<bool>& b_correct) {
  if (a_correct.size() != b_correct.size()) {
    std::string message = "mcnemar: the two outcome vectors differ in length (";
    message.append(std::to_string(a_correct.size()))
        .append(" vs ")
        .append(std::to_string(b_correct.size()))
        .append(")");
    throw Error(message);
  }
  std::int64_t b = 0, c = 0;
  for (std::size_t i = 0; i < a_correct.size(); ++i) {
    if (a_correct[i] && !b_correct[i]) ++b;
    if (!a_correct[i] && b_correct[i]) ++c;
  }
  return mcnemar_exact(b, c);
}

}  // namespace vprbench::stats
