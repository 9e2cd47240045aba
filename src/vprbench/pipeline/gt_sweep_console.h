#pragma once
// What `vprbench gt-sweep` prints: per orientation, AUC-PR per technique (rows) and ground truth (columns), then
// per ground truth Kendall's tau-b against the given one, the top technique and whether it changed.
#include <string>

#include "vprbench/results/gt_sweep_record.h"

namespace vprbench::pipeline {

// "orientation original (111 queries x 111 refs), centre diagonal" then the AUC-PR table.
std::string gt_sweep_auc_table(const results::GtSweepDocument& document, const results::GtSweepOrientation& o);
// tolerance | GT pairs | tau-b vs given | top technique | changed vs previous | changed vs given
std::string gt_sweep_stability_table(const results::GtSweepDocument& document, const results::GtSweepOrientation& o);
// "0.912" for a value, "undefined (reason)" otherwise.
std::string gt_sweep_tau_text(const MetricValue& tau);

}  // namespace vprbench::pipeline
