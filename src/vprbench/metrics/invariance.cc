// The separation of an invariance analysis' two score curves (metrics/invariance.h; formulas in
// docs/metrics.md, "Invariance").
#include "vprbench/metrics/invariance.h"

#include <cmath>
#include <limits>
#include <string>

#include "vprbench/core/error.h"

namespace vprbench {

namespace {

// The unsigned shoelace area of the original's polygon: (i, same_i) for i = 0..n-1, then (i, different_i)
// for i = 0..n-1 (the same direction, not reversed), closed back at (0, same_0). Not the area between
// the curves: the two runs sweep opposite signed areas, so flat curves at 1 and 0 give 0.
double original_shoelace(const std::vector<double>& same, const std::vector<double>& different) {
  const std::size_t n = same.size();
  auto x = [&](std::size_t k) { return static_cast<double>(k < n ? k : k - n); };
  auto y = [&](std::size_t k) { return k < n ? same[k] : different[k - n]; };
  double twice = 0;
  for (std::size_t k = 0; k < 2 * n; ++k) {
    const std::size_t next = (k + 1) % (2 * n);
    twice += x(k) * y(next) - x(next) * y(k);
  }
  return std::abs(twice) / 2;
}

}  // namespace

CurveSeparation separate_curves(const std::vector<double>& same, const std::vector<double>& different,
                                Protocol protocol) {
  if (same.empty() || different.empty())
    throw Error(std::string("invariance curves: empty (same-place ")
                    .append(std::to_string(same.size()))
                    .append(" points, different-place ")
                    .append(std::to_string(different.size()))
                    .append(")"));
  if (same.size() != different.size())
    throw Error(std::string("invariance curves: the same-place curve has ")
                    .append(std::to_string(same.size()))
                    .append(" points but the different-place curve ")
                    .append(std::to_string(different.size())));

  // A NaN score is a pair the technique could not score: it cannot show that the places are told apart.
  // A NaN different-place score makes the highest one unknown, so every margin is NaN; a NaN same-place
  // score makes its own margin NaN. A NaN margin counts as "not separated" for the limit, and NaN flows
  // into the area as arithmetic gives it (an unknown area is not a number).
  double highest_different = -std::numeric_limits<double>::infinity();
  for (const double d : different) {
    if (std::isnan(d)) {
      highest_different = d;
      break;
    }
    if (d > highest_different) highest_different = d;
  }

  CurveSeparation out;
  out.margins.reserve(same.size());
  for (std::size_t i = 0; i < same.size(); ++i) {
    out.area_between += same[i] - different[i];
    const double margin = same[i] - highest_different;
    out.margins.push_back(margin);
    // !(margin > 0): equal at a step is the limit, and so is NaN.
    if (!out.limit && !(margin > 0)) out.limit = i;
  }
  if (protocol == Protocol::kVprBench) out.shoelace = original_shoelace(same, different);
  return out;
}

}  // namespace vprbench
