#pragma once
// ROC curve of the top-1 detector and its area. Who counts as a negative differs by protocol
// (docs/metrics.md): the original takes every query that is not a correct top-1; standard takes the true
// negatives (queries whose place is not in the map).
#include <span>
#include <string>

#include "vprbench/metrics/metrics.h"
#include "vprbench/metrics/query_outcome.h"

namespace vprbench::metrics_detail {

struct RocSummary {
  Curve curve;  // x = FPR, y = TPR; empty when undefined
  MetricValue auc;
  std::string note;  // set when the value needs explaining (the original's -1)
};

RocSummary compute_roc(std::span<const QueryOutcome> queries, Protocol protocol);

}  // namespace vprbench::metrics_detail
