#include "vprbench/metrics/trajectory.h"

#include <optional>

namespace vprbench::metrics_detail {

TrajectorySummary compute_tp_trajectory(const std::vector<bool>& correct, Protocol protocol) {
  TrajectorySummary s;
  std::optional<std::size_t> previous;
  if (protocol == Protocol::kVprBench && !correct.empty()) previous = 0;
  for (std::size_t i = 0; i < correct.size(); ++i) {
    if (!correct[i]) continue;
    if (previous && i > *previous) s.gaps.push_back(static_cast<int>(i - *previous));
    previous = i;
  }
  for (const int gap : s.gaps) ++s.histogram[gap];
  if (s.gaps.empty())
    s.note = protocol == Protocol::kVprBench
                 ? "true-positive trajectory: no gaps (no correct query after query 0); the original crashes here"
                 : "true-positive trajectory: no gaps (fewer than two correct queries)";
  return s;
}

}  // namespace vprbench::metrics_detail
