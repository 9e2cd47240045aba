#pragma once
// `vprbench sweep`: one technique run once per value of a spec parameter, as one normal evaluation (so the
// output folder is an eval folder, and --resume and --append work as for `vprbench eval`), then sweep.json and
// sweep.csv beside results.json, and the report with its sweep section.
#include <vector>

#include "vprbench/analysis/sweep_plan.h"
#include "vprbench/pipeline/evaluate_options.h"
#include "vprbench/results/sweep_record.h"

namespace vprbench {

struct SweepOptions {
  // One dataset, the output folder and mode, metrics, threads, images, command line, report; `techniques` and
  // `technique_names` are filled from the plan.
  EvaluateOptions eval;
  std::string technique;                             // base spec ("hog", "cohog:et=0.5")
  std::vector<analysis::SweepParameter> parameters;  // the swept one first; more step in lockstep with it
};

// Throws vprbench::Error (one line) on bad input before any run: the plan's errors (analysis/sweep_plan.h), a
// value the technique refuses (its own message, from evaluate()'s prepare step), an --append or --resume onto a
// sweep of another technique or parameter.
results::SweepDocument run_sweep(const SweepOptions& options);

}  // namespace vprbench
