#pragma once
// timing.json: the whole TimingDocument (`vprbench timing`), and its strict reader. Non-finite numbers are written
// as null and read back as NaN, like results.json. Schema in docs/timing.md.
#include <filesystem>

#include "vprbench/results/timing_record.h"

namespace vprbench::results {

// Written atomically (io/atomic_file.h).
void write_timing_json(const TimingDocument& document, const std::filesystem::path& file);
// Throws vprbench::Error naming the file and the field (not JSON, a missing or mistyped field).
TimingDocument read_timing_json(const std::filesystem::path& file);

}  // namespace vprbench::results
