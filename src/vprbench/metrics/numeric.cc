#include "vprbench/metrics/numeric.h"

#include <vector>

namespace vprbench::metrics_detail {

namespace {

// Mirrors numpy's DOUBLE_pairwise_sum: plain loop below 8 values, 8 interleaved accumulators up to the
// 128-value block, halves (rounded down to a multiple of 8) above.
double pairwise(const double* a, std::size_t n) {
  if (n < 8) {
    double res = 0.0;
    for (std::size_t i = 0; i < n; ++i) res += a[i];
    return res;
  }
  if (n <= 128) {
    double r[8];
    for (std::size_t j = 0; j < 8; ++j) r[j] = a[j];
    std::size_t i = 8;
    for (; i < n - (n % 8); i += 8)
      for (std::size_t j = 0; j < 8; ++j) r[j] += a[i + j];
    double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) res += a[i];
    return res;
  }
  std::size_t n2 = n / 2;
  n2 -= n2 % 8;
  return pairwise(a, n2) + pairwise(a + n2, n - n2);
}

}  // namespace

double numpy_sum(std::span<const double> values) { return pairwise(values.data(), values.size()); }

double sklearn_auc(std::span<const double> x, std::span<const double> y) {
  if (x.size() < 2) return 0.0;
  bool any_decrease = false;
  for (std::size_t i = 1; i < x.size(); ++i) any_decrease = any_decrease || x[i] < x[i - 1];
  // np.trapz: d * (y[1:] + y[:-1]) / 2.0, evaluated in that order, then summed pairwise.
  std::vector<double> terms(x.size() - 1);
  for (std::size_t i = 0; i + 1 < x.size(); ++i) terms[i] = (x[i + 1] - x[i]) * (y[i + 1] + y[i]) / 2.0;
  const double area = numpy_sum(terms);
  return any_decrease ? -area : area;
}

}  // namespace vprbench::metrics_detail
