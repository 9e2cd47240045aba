#include "vprbench/report/invariance_report.h"

#include "vprbench/report/html_report.h"
#include "vprbench/results/results_json.h"

namespace vprbench::report {

void write_invariance_report(const results::InvarianceDocument& document, const std::filesystem::path& out_dir) {
  ReportSources sources;
  sources.invariance = document;
  // The document in hand, not invariance.json, is drawn: the caller may not have written it (yet).
  const auto results_json = out_dir / "results.json";
  if (std::filesystem::exists(results_json)) sources.results = results::read_results_json(results_json);
  (void)write_report(sources, out_dir);
}

}  // namespace vprbench::report
