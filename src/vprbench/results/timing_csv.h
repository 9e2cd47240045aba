#pragma once
// timing.csv: one tidy row per technique and map size (technique, z, measured_s_median, measured_s_min,
// measured_s_max, model_s, ratio, repeats, distinct, real, cpu_s_median), and its reader.
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/results/timing_record.h"

namespace vprbench::results {

struct TimingCsvRow {
  std::string technique;
  std::size_t z = 0;
  double median_s = 0, min_s = 0, max_s = 0, model_s = 0, ratio = 0;
  std::size_t repeats = 0, distinct = 0, real = 0;
  double cpu_median_s = 0;
};

void write_timing_csv(const TimingDocument& document, const std::filesystem::path& file);
// Throws vprbench::Error naming the file, the line and the problem.
std::vector<TimingCsvRow> read_timing_csv(const std::filesystem::path& file);

}  // namespace vprbench::results
