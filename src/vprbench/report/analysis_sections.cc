#include "vprbench/report/analysis_sections.h"

#include "vprbench/report/gt_sweep_section.h"
#include "vprbench/report/sweep_section.h"
#include "vprbench/report/timing_section.h"

namespace vprbench::report {

const std::vector<AnalysisSectionSource>& analysis_section_sources() {
  // One line per meta-analysis: {file, title, builder}. The builders live in their own files.
  static const std::vector<AnalysisSectionSource> sources = {
      {"gt_sweep.json", "Ground-truth sweep", gt_sweep_section_from},
      {"sweep.json", "Parameter sweep", sweep_section},
      {"timing.json", "Retrieval time against map size", build_timing_section_from},
  };
  return sources;
}

std::vector<const AnalysisSectionSource*> present_analysis_sections(const std::filesystem::path& outdir) {
  std::vector<const AnalysisSectionSource*> present;
  for (const auto& source : analysis_section_sources())
    if (std::filesystem::exists(outdir / source.file)) present.push_back(&source);
  return present;
}

}  // namespace vprbench::report
