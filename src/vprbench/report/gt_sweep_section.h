#pragma once
// The report's part for a ground-truth sweep (OUTDIR/gt_sweep.json, `vprbench gt-sweep`): what was done, a figure
// of AUC-PR against the tolerance with one line per technique (a panel per orientation), the AUC-PR and R@1
// tables, the rank-stability table (Kendall's tau-b against the given ground truth, the top technique and where
// it changes), and its provenance. Listed in analysis_sections.cc.
#include <filesystem>

#include "vprbench/report/analysis_sections.h"
#include "vprbench/report/plots/chart.h"
#include "vprbench/results/gt_sweep_record.h"

namespace vprbench::report {

// AUC-PR against the tolerance k: one panel per orientation, one line per technique (colours in technique order).
plots::Figure gt_sweep_figure(const results::GtSweepDocument& document);

// Draws OUTDIR/figures/gt_sweep_auc_pr.png and .svg and returns the section.
PageSection build_gt_sweep_section(const results::GtSweepDocument& document, const std::filesystem::path& outdir);

// Reads OUTDIR/gt_sweep.json (results/gt_sweep_json.h), then as above: the analysis_sections.cc builder.
PageSection gt_sweep_section_from(const std::filesystem::path& outdir);

}  // namespace vprbench::report
