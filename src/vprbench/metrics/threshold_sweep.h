#pragma once
// A detector that says "match" when a query's confidence is >= t, swept over every distinct confidence.
#include <cstddef>
#include <span>
#include <vector>

#include "vprbench/metrics/query_outcome.h"

namespace vprbench::metrics_detail {

// Which side of the detection problem a query is on.
enum class Side : signed char { kExcluded, kPositive, kNegative };

// The distinct confidences, highest first, with how many positives / negatives score at or above each
// (scikit-learn's _binary_clf_curve: ties grouped into one threshold).
struct ThresholdSweep {
  std::vector<double> thresholds;
  std::vector<std::size_t> tp, fp;
  std::size_t size() const { return thresholds.size(); }
};

// `sides[i]` places query i; excluded queries take no part (the standard ROC leaves out wrongly matched
// queries that do have a match: they are neither a detection nor a false alarm on a new place).
ThresholdSweep sweep_thresholds(std::span<const QueryOutcome> queries, std::span<const Side> sides);

}  // namespace vprbench::metrics_detail
