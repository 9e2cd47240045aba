#pragma once
// The report of an invariance analysis, for `vprbench invariance` to call once it has written invariance.json.
// There is one report per output folder, OUTDIR/report.html: it gains an "Invariance" section (what the curves
// mean, per variation set an ABC and limit leaderboard and one figure per axis with every technique) and the
// analysis's provenance. When OUTDIR/results.json exists too, the evaluation's sections stay in the page;
// `vprbench report OUTDIR` rebuilds the same page from whichever of results.json and invariance.json exist
// (report/html_report.h).
#include <filesystem>

#include "vprbench/results/invariance_record.h"

namespace vprbench::report {

// Writes OUTDIR/figures/invariance_<set>_<axis>.png and .svg and OUTDIR/report.html (atomically), with the
// evaluation's sections when OUTDIR/results.json exists. Throws vprbench::Error naming the file and the problem
// (a malformed results.json, a figure that cannot be written).
void write_invariance_report(const results::InvarianceDocument& document, const std::filesystem::path& out_dir);

}  // namespace vprbench::report
