#pragma once
// Precision-recall curve of the top-1 detector and the metrics read off it (AUC-PR, extended precision,
// recall at a precision level, max F1). Formulas per protocol: docs/metrics.md.
#include <span>

#include "vprbench/metrics/metrics.h"
#include "vprbench/metrics/query_outcome.h"

namespace vprbench::metrics_detail {

struct PrSummary {
  Curve curve;  // x = recall, y = precision
  MetricValue auc, recall_at_100_precision, recall_at_reduced_precision, extended_precision, f1_max;
};

// `reduced_precision` is the level of recall_at_reduced_precision (0.95 for results.json).
PrSummary compute_pr(std::span<const QueryOutcome> queries, Protocol protocol, double reduced_precision = 0.95);

}  // namespace vprbench::metrics_detail
