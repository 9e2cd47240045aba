#pragma once
// sweep.csv: one tidy row per sweep value: run, one column per swept parameter (named after it), one per metric of
// the sweep (its metric-table key: AUC-PR and R@1 by default), descriptor_bytes, descriptor_dims, descriptor_dtype,
// encode_s_per_image, match_s_per_pair, spec.
// Empty cells are undefined or unknown values. And its reader, for tests and tools.
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/results/metric_table.h"
#include "vprbench/results/sweep_record.h"

namespace vprbench::results {

struct SweepCsv {
  std::vector<std::string> parameters;  // from the header
  std::vector<MetricRef> metrics;       // from the header
  std::vector<SweepPoint> points;
};

void write_sweep_csv(const SweepDocument& document, const std::filesystem::path& file);
// Throws vprbench::Error naming the file, the line and the problem.
SweepCsv read_sweep_csv(const std::filesystem::path& file);

}  // namespace vprbench::results
