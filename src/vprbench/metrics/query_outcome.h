#pragma once
// What every threshold-based metric needs of one query, derived once from its ranking and ground truth.

namespace vprbench::metrics_detail {

struct QueryOutcome {
  double confidence = 0.0;  // top-1 score; -inf for a query with no finite score
  bool correct = false;     // top-1 ref is in the ground truth (never for a true negative)
  bool has_match = false;   // non-empty ground truth
};

}  // namespace vprbench::metrics_detail
