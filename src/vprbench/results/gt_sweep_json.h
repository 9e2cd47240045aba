#pragma once
// gt_sweep.json: the whole GtSweepDocument, and its strict reader. A metric is a number, or null with its
// reason under the entry's "undefined" object. Schema in docs/gt-sweep.md.
#include <filesystem>

#include "vprbench/results/gt_sweep_record.h"

namespace vprbench::results {

// Written atomically (io/atomic_file.h).
void write_gt_sweep_json(const GtSweepDocument& document, const std::filesystem::path& file);
// Throws vprbench::Error naming the file and the JSON path of the problem (not JSON, a missing or mistyped field,
// levels that do not match the document's tolerances or techniques).
GtSweepDocument read_gt_sweep_json(const std::filesystem::path& file);

}  // namespace vprbench::results
