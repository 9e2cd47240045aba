#pragma once
// True-positive trajectory distribution: gaps, in frames (1 m per frame in the paper), between consecutive
// correctly matched queries, and their histogram.
#include <map>
#include <string>
#include <vector>

#include "vprbench/metrics/metrics.h"

namespace vprbench::metrics_detail {

struct TrajectorySummary {
  std::vector<int> gaps;
  std::map<int, int> histogram;  // gap -> count, only gaps that occur
  std::string note;              // set when there are no gaps to report
};

// vprbench starts as if query 0 were correct (the first gap runs from query 0); standard starts at the
// first query that is actually correct.
TrajectorySummary compute_tp_trajectory(const std::vector<bool>& correct, Protocol protocol);

}  // namespace vprbench::metrics_detail
