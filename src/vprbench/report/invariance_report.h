#pragma once
// The invariance analysis in the report: one figure per axis with every technique, the ABC and limit
// leaderboard, and its section of report.html, drawn from the invariance record alone. (Declaration only on
// this branch: the definition comes with the report's branch of issue 10.)
#include <filesystem>

#include "vprbench/results/invariance_record.h"

namespace vprbench::report {

void write_invariance_report(const results::InvarianceDocument& document, const std::filesystem::path& out_dir);

}  // namespace vprbench::report
