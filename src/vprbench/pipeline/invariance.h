#pragma once
// `vprbench invariance`: every technique on every variation-quantified set (analysis/invariance.h), recorded
// in OUTDIR/invariance.json and invariance.csv after every run ("complete": false until the last), a table per
// set on stdout, then the report's invariance section (report/invariance_report.h).
#include <cstddef>
#include <filesystem>

#include "vprbench/pipeline/invariance_options.h"

namespace vprbench {

struct InvarianceSummary {
  std::filesystem::path invariance_json, invariance_csv;
  std::size_t runs = 0;
};

// Throws vprbench::Error on bad input before writing anything (techniques are built and sets loaded first);
// runs already finished stay on disk ("complete": false) when a later one fails.
InvarianceSummary run_invariance(const InvarianceCommandOptions& options);

}  // namespace vprbench
