#pragma once
// The parts of report.html drawn from an invariance analysis (invariance.json): the banner of an incomplete
// analysis, the "Invariance" section (what the curves mean, one leaderboard and one figure per axis for each
// variation set) and its part of "How these results were made". html_report.cc puts them in the page, beside
// or instead of the evaluation's sections.
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/results/invariance_record.h"

namespace vprbench::report {

struct InvarianceSection {
  std::string meta_html;        // one line under the page title: sets × techniques, protocol, when, by which version
  std::string banner_html;      // "" for a complete document
  std::string nav_html;         // the links to the section and to each set
  std::string body_html;        // <h2 id="invariance">Invariance</h2> ...
  std::string provenance_html;  // the tables of how invariance.json was made (versions, sets, runs)
  std::vector<std::filesystem::path> figures;  // every PNG and SVG written
};

// Draws the figures into OUTDIR/figures/ (invariance_<set>_<axis>.png and .svg) and returns the HTML.
InvarianceSection build_invariance_section(const results::InvarianceDocument& document,
                                           const std::filesystem::path& outdir);

}  // namespace vprbench::report
