#pragma once
// The per-dataset figures drawn from the curves and metrics in results.json: precision-recall, RecallRate@N,
// ROC and the true-positive trajectory distribution. Each technique keeps its colour across all figures
// (its position in ResultsDocument::techniques()).
#include <optional>
#include <string>

#include "vprbench/report/plots/chart.h"
#include "vprbench/results/run_record.h"

namespace vprbench::report::plots {

Figure pr_figure(const results::ResultsDocument& data, const std::string& dataset);
Figure recall_at_n_figure(const results::ResultsDocument& data, const std::string& dataset);
// Empty when no run of the dataset has a ROC curve (no negatives to rank against).
std::optional<Figure> roc_figure(const results::ResultsDocument& data, const std::string& dataset);
// Empty when no run of the dataset has a true-positive gap histogram.
std::optional<Figure> tp_gap_figure(const results::ResultsDocument& data, const std::string& dataset);

}  // namespace vprbench::report::plots
