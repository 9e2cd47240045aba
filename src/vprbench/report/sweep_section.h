#pragma once
// The report's part for a `vprbench sweep` (sweep.json): accuracy (AUC-PR, RecallRate@1) against descriptor
// bytes on a log axis with t_m on a second axis, each point labelled with its value, and the table of values.
// Listed in analysis_sections.cc; the eval's own sections stay (a sweep folder is an eval folder).
#include <filesystem>

#include "vprbench/report/analysis_sections.h"
#include "vprbench/results/sweep_record.h"

namespace vprbench::report {

// Draws OUTDIR/figures/sweep_accuracy_bytes.{png,svg} and returns the HTML.
PageSection build_sweep_section(const results::SweepDocument& document, const std::filesystem::path& outdir);
// Reads OUTDIR/sweep.json, then as above.
PageSection sweep_section(const std::filesystem::path& outdir);

}  // namespace vprbench::report
