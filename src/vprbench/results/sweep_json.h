#pragma once
// sweep.json: the whole SweepDocument, and its strict reader. Undefined metrics and unknown sizes or times are
// written as null. Schema in docs/sweep.md.
#include <filesystem>

#include "vprbench/results/sweep_record.h"

namespace vprbench::results {

// Written atomically (io/atomic_file.h).
void write_sweep_json(const SweepDocument& document, const std::filesystem::path& file);
// Throws vprbench::Error naming the file and the problem (not JSON, a missing or mistyped field).
SweepDocument read_sweep_json(const std::filesystem::path& file);

}  // namespace vprbench::results
