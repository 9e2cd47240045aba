#pragma once
// `vprbench gt-sweep`: every technique evaluated once on one dataset (through prepare() and evaluate_one(), as an
// eval does), its scores then measured against ground truths of growing tolerance (analysis/gt_sweep.h), with
// the swap of queries and references on request; OUTDIR/gt_sweep.json and gt_sweep.csv, tables on stdout, then
// the report (report/gt_sweep_section.h). docs/gt-sweep.md.
#include <filesystem>

#include "vprbench/pipeline/gt_sweep_options.h"
#include "vprbench/results/gt_sweep_record.h"

namespace vprbench {

struct GtSweepSummary {
  std::filesystem::path gt_sweep_json, gt_sweep_csv;
  results::GtSweepDocument document;
};

// Throws vprbench::Error on bad input before writing anything (techniques built, the dataset loaded and the
// diagonal's Q == R checked first).
GtSweepSummary run_gt_sweep(const GtSweepCommandOptions& options);

}  // namespace vprbench
