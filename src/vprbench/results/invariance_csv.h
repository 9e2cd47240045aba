#pragma once
// invariance.csv: one tidy row per set, technique, axis and step (set, technique, axis, unit, value, label,
// same, different, margin, same_raw, different_raw, same_missing, different_missing), and its reader.
#include <filesystem>
#include <vector>

#include "vprbench/results/invariance_record.h"

namespace vprbench::results {

struct InvarianceCsvRow {
  std::string set, technique, axis, unit;
  InvariancePoint point;  // value, label, same, different, margin, raws and missing flags (image paths empty)
};

void write_invariance_csv(const InvarianceDocument& document, const std::filesystem::path& file);
// Throws vprbench::Error naming the file, the line and the problem.
std::vector<InvarianceCsvRow> read_invariance_csv(const std::filesystem::path& file);

}  // namespace vprbench::results
