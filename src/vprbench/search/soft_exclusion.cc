#include "vprbench/search/soft_exclusion.h"

#include <cmath>
#include <limits>

namespace vprbench {

std::size_t move_soft_refs_to_bottom(ScoreMatrix& scores, const std::vector<std::vector<int>>& soft_refs) {
  std::size_t moved = 0;
  for (std::size_t q = 0; q < soft_refs.size() && q < scores.rows; ++q) {
    if (soft_refs[q].empty()) continue;
    double* row = scores.row(q);
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < scores.cols; ++r)
      if (std::isfinite(row[r]) && row[r] < lowest) lowest = row[r];
    if (!std::isfinite(lowest)) continue;
    // -DBL_MAX has no finite double below it: the soft refs then tie with it, still at the bottom.
    const double bottom = lowest == std::numeric_limits<double>::lowest()
                              ? lowest
                              : std::nextafter(lowest, -std::numeric_limits<double>::infinity());
    for (const int r : soft_refs[q]) {
      if (r < 0 || static_cast<std::size_t>(r) >= scores.cols) continue;
      row[r] = bottom;
      ++moved;
    }
  }
  return moved;
}

}  // namespace vprbench
