#pragma once
// The parts of report.html drawn from the meta-analyses of an output folder, each from its own document beside
// results.json and invariance.json: gt_sweep.json (`vprbench gt-sweep`), sweep.json (`vprbench sweep`),
// timing.json (`vprbench timing`). One table lists them (analysis_sections.cc); html_report.cc puts every one
// whose file exists into the page, after the evaluation's and the invariance sections. Adding a meta-analysis
// to the report = one builder (its own file) + one line in that table.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace vprbench::report {

// One part of the page, like InvarianceSection: each string may be empty.
struct PageSection {
  std::string meta_html;                       // one line under the page title
  std::string banner_html;                     // e.g. an incomplete document
  std::string nav_html;                        // <a href="#..."> links
  std::string body_html;                       // <h2 id="...">...</h2> ...
  std::string provenance_html;                 // its part of "How these results were made"
  std::vector<std::filesystem::path> figures;  // every PNG and SVG written
};

struct AnalysisSectionSource {
  std::string file;   // the document's name in OUTDIR, e.g. "gt_sweep.json"
  std::string title;  // e.g. "Ground-truth sweep", heads its provenance part
  // Reads OUTDIR/<file> (it exists), draws its figures into OUTDIR/figures/ and returns the HTML. Throws
  // vprbench::Error naming the file and the problem when the document is malformed.
  std::function<PageSection(const std::filesystem::path& outdir)> build;
};

// Every meta-analysis the report knows, in page order.
const std::vector<AnalysisSectionSource>& analysis_section_sources();

// The sources whose file exists in `outdir`.
std::vector<const AnalysisSectionSource*> present_analysis_sections(const std::filesystem::path& outdir);

}  // namespace vprbench::report
