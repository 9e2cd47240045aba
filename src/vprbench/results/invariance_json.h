#pragma once
// invariance.json: the whole InvarianceDocument, and its reader. NaN and infinities are written as null and
// read back as NaN, like results.json. Schema in docs/results-format.md, "invariance.json".
#include <filesystem>

#include "vprbench/results/invariance_record.h"

namespace vprbench::results {

// Written atomically (io/atomic_file.h).
void write_invariance_json(const InvarianceDocument& document, const std::filesystem::path& file);
// Throws vprbench::Error naming the file and the problem (not JSON, a missing or mistyped field).
InvarianceDocument read_invariance_json(const std::filesystem::path& file);

}  // namespace vprbench::results
