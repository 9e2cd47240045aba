#pragma once
// gt_sweep.csv: one tidy row per orientation, tolerance and technique (orientation, tolerance, technique, auc_pr,
// recall_at_1, recall_at_5, extended_precision), the given ground truth's rows with tolerance "given"; an undefined
// metric is an empty cell (pandas reads it as NaN). And its reader, for tests and tools.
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
  std::optional<double> auc_pr, recall_at_1, recall_at_5, extended_precision;  // empty = undefined
};

// The header line's cells, in order.
const std::vector<std::string>& gt_sweep_csv_columns();

void write_gt_sweep_csv(const GtSweepDocument& document, const std::filesystem::path& file);
// Throws vprbench::Error naming the file, the line and the problem.
std::vector<GtSweepCsvRow> read_gt_sweep_csv(const std::filesystem::path& file);

}  // namespace vprbench::results
