#pragma once
// gt_sweep.csv: one tidy row per orientation, tolerance and technique (orientation, tolerance, technique, then one
// column per metric of the sweep, named by its metric-table key: AUC-PR, R@1, R@5 and extended precision by
// default), the given ground truth's rows with tolerance "given"; an undefined metric is an empty cell (pandas reads
// it as NaN). And its reader, for tests and tools.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/results/gt_sweep_record.h"

namespace vprbench::results {

struct GtSweepCsvRow {
  std::string orientation;
  std::optional<int> tolerance;  // empty = "given"
  std::string technique;
  std::vector<MetricRef> metrics;             // the header's metric columns
  std::vector<std::optional<double>> values;  // aligned with `metrics`; empty = undefined

  std::optional<double> value(const MetricRef& metric) const;  // empty when undefined or not a column
};

// The header line's cells, in order.
std::vector<std::string> gt_sweep_csv_columns(const GtSweepDocument& document);

void write_gt_sweep_csv(const GtSweepDocument& document, const std::filesystem::path& file);
// Throws vprbench::Error naming the file, the line and the problem.
std::vector<GtSweepCsvRow> read_gt_sweep_csv(const std::filesystem::path& file);

}  // namespace vprbench::results
