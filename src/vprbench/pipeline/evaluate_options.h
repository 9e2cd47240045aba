#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/io/image_io.h"
#include "vprbench/metrics/metrics.h"

namespace vprbench {

// What `vprbench eval` asks for: every technique on every dataset, every metric, written to an output
// folder (results.json, summary.csv, per_query/, optional scores/, and the HTML report).
struct EvaluateOptions {
  std::vector<std::filesystem::path> datasets;
  std::vector<std::string> techniques;  // spec strings
  MetricsOptions metrics;
  bool save_scores = false;
  bool write_report = true;  // OUTDIR/report.html and OUTDIR/figures/ (report/html_report.h)
  std::filesystem::path out;
  int threads = 0;  // 0 = all cores
  bool show_progress = false;
  // Pixel cap and damaged images (--max-image-pixels, --allow-damaged-images), handed to the techniques.
  ImageReadOptions images;
  std::string command_line;  // recorded in results.json as "command"

  // Throws vprbench::Error naming the first bad option.
  void check() const;
};

}  // namespace vprbench
