#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/metrics/metrics.h"

namespace vprbench {

// The place-matching analysis: every technique on every dataset, every metric, written to an output folder
// (results.json, summary.csv, per_query/, optional scores/, and the HTML report).
struct EvalOptions {
  std::vector<std::filesystem::path> datasets;
  std::vector<std::string> techniques;  // spec strings
  MetricsOptions metrics;
  bool save_scores = false;
  bool write_report = true;  // OUTDIR/report.html and OUTDIR/figures/ (report/html_report.h)
  std::filesystem::path out;
  int threads = 0;           // 0 = all cores
  bool show_progress = false;
  std::string command_line;  // recorded in results.json as "command"
};

struct EvalSummary {
  std::filesystem::path results_json;
  std::size_t runs = 0;
};

// Runs the analysis. Throws vprbench::Error on bad input, before writing anything when the problem is
// found while loading; results of runs already finished are kept on disk.
EvalSummary run_place_matching(const EvalOptions& options);

}  // namespace vprbench
