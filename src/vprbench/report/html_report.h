#pragma once
// The HTML report of an output folder: OUTDIR/report.html, one self-contained file (figures inline as base64
// PNG, no network, no JavaScript). From OUTDIR/results.json (an evaluation): the leaderboards, the figures and
// how the results were made (plus the per-query CSVs and dataset images it names, for exemplar matches, when
// they exist); from OUTDIR/invariance.json (an invariance analysis): the Invariance section and its provenance.
// From the meta-analyses' documents beside them (gt_sweep.json, sweep.json, timing.json: report/analysis_sections.h),
// their sections. Any of them; a folder with only one gets a report with only its sections. The figures are also
// written as OUTDIR/figures/<dataset>_<figure>.png and .svg, and OUTDIR/figures/invariance_<set>_<axis>.png and .svg.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/results/invariance_record.h"
#include "vprbench/results/run_record.h"

namespace vprbench {

struct ReportOptions {
  // Retrieval rate vs platform speed: FPS_req = K V against FPS_VPR = 1 / (t_e + t_m Z), V in 0..max_speed.
  double frames_per_metre = 0.5;                               // K
  std::vector<double> map_sizes{1, 10, 100, 500, 1000, 5000};  // Z
  double max_speed_mps = 95;
  // Exemplar matches: these query indices, or `exemplar_count` spread over each dataset when empty.
  std::vector<int> exemplar_queries;
  int exemplar_count = 4;
  bool exemplars = true;  // false: skip the image grid even when images exist

  void check() const;  // throws vprbench::Error naming the bad option
};

// What write_report produced (for the CLI's message and for tests).
struct ReportOutput {
  std::filesystem::path html;
  std::vector<std::filesystem::path> figures;  // every PNG and SVG written
  std::vector<std::string> notes;              // figures skipped and why
};

// The documents a report is drawn from: at least one.
struct ReportSources {
  std::optional<results::ResultsDocument> results;        // OUTDIR/results.json
  std::optional<results::InvarianceDocument> invariance;  // OUTDIR/invariance.json
};

// Reads whichever of OUTDIR/results.json and OUTDIR/invariance.json exist and writes OUTDIR/report.html
// (atomically) and OUTDIR/figures/. Throws vprbench::Error (naming the file and the problem) when neither
// exists or one is malformed.
ReportOutput write_report_files(const std::filesystem::path& outdir, const ReportOptions& options = {});

// The same from documents in memory (the invariance command passes the document it has just written).
// Throws vprbench::Error when `sources` holds neither document.
ReportOutput write_report(const ReportSources& sources, const std::filesystem::path& outdir,
                          const ReportOptions& options = {});

}  // namespace vprbench
