#pragma once
// Summation and trapezoid rules that give the same bits as numpy / scikit-learn, so that the vprbench
// protocol reproduces the original's floating-point results exactly, not just to a tolerance.
#include <span>

namespace vprbench::metrics_detail {

// numpy's pairwise summation (np.add.reduce on a contiguous float64 array).
double numpy_sum(std::span<const double> values);

// sklearn.metrics.auc(x, y): np.trapz(y, x), negated when x is non-increasing. x must be monotonic
// (the callers build it so); an empty or one-point curve has area 0.
double sklearn_auc(std::span<const double> x, std::span<const double> y);

}  // namespace vprbench::metrics_detail
