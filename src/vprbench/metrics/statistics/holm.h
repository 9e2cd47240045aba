#pragma once
// Holm-Bonferroni step-down adjustment for a family of m p-values (e.g. every pair of techniques in a
// compare matrix). With the p-values sorted ascending, p_(1) <= ... <= p_(m):
//   adj_(i) = max_{j <= i} min(1, (m - j + 1) p_(j)),
// returned in the input order. Rejecting where adj <= alpha controls the family-wise error rate at alpha.
// Equal p-values keep their input order (stable sort); the result does not depend on that order.
#include <span>
#include <vector>

namespace vprbench::stats {

// Throws vprbench::Error when a p-value is NaN or outside [0, 1]. An empty input gives an empty result.
std::vector<double> holm_adjust(std::span<const double> p_values);

}  // namespace vprbench::stats
