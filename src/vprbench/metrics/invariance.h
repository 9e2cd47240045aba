#pragma once
// How far apart two score curves of an invariance analysis are: place A's keyframe against place A's varied
// images (same) and against place B's (different), one value per step of a variation axis. Formulas in
// docs/metrics.md, "Invariance".
#include <cstddef>
#include <optional>
#include <vector>

#include "vprbench/core/protocol.h"

namespace vprbench {

struct CurveSeparation {
  // Area between the curves with unit spacing: sum_i (same_i - different_i). The ideal (same = 1,
  // different = 0 everywhere) equals the number of steps n, as the paper states.
  double area_between = 0;
  // same_i - max_j different_j: how far each same-place score stands above the best different-place score.
  std::vector<double> margins;
  // The first step i whose same-place score is at or below some different-place score (margin_i <= 0);
  // empty when the technique separates the places at every step. A NaN score cannot separate: a NaN margin
  // (a NaN same_i, or any NaN different_j, which makes every margin NaN) counts as the limit, and the area is
  // then NaN.
  std::optional<std::size_t> limit;
  // Protocol::kVprBench only: the original's value, the unsigned shoelace area of the polygon
  // (x_i, same_i) for i = 0..n-1, then (x_i, different_i) for i = 0..n-1 in the same direction, closed at
  // (x_0, same_0), with x_i = i (flat curves at 1 and 0 give 0, not n).
  std::optional<double> shoelace;
};

// Throws vprbench::Error when the curves differ in length or are empty.
CurveSeparation separate_curves(const std::vector<double>& same, const std::vector<double>& different,
                                Protocol protocol);

}  // namespace vprbench
