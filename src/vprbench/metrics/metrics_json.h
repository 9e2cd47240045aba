#pragma once
#include <nlohmann/json.hpp>

#include "vprbench/metrics/metrics.h"

namespace vprbench {

// results.json "metrics" object: auc_pr, auc_roc, accuracy, recall_at_n {"1": x, ...},
// recall_at_100_precision, recall_at_95_precision, extended_precision, f1_max, map, pcu, rmf, tmf.
// An undefined metric is null and its reason is under "undefined": {"auc_roc": "no true negatives", ...}.
nlohmann::json metrics_to_json(const Metrics& metrics);
// results.json "curves" object: {"pr": {"recall", "precision", "thresholds"}, "roc": {"fpr", "tpr",
// "thresholds"} (absent when undefined), "tp_gaps": {"gaps", "histogram": {"gap": count}}}.
nlohmann::json curves_to_json(const Metrics& metrics);

}  // namespace vprbench
