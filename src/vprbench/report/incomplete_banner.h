#pragma once
// The warning at the top of a report drawn from an incomplete results.json ("complete": false: the evaluation
// was stopped, a run failed, or it is still running), so a reader never takes a partial leaderboard for the
// whole one. It names what it can tell is missing: the run a signal stopped ("interrupted") and the
// dataset × technique pairs that other runs imply but results.json lacks.
#include <string>

#include "vprbench/results/invariance_record.h"
#include "vprbench/results/run_record.h"

namespace vprbench::report {

// The banner as an HTML fragment (<div class="banner" id="incomplete">), or "" for a complete document.
std::string incomplete_banner_html(const results::ResultsDocument& data);
// The same for an incomplete invariance.json (<div class="banner" id="incomplete-invariance">): the
// set × technique pairs that other runs imply but the document lacks.
std::string incomplete_banner_html(const results::InvarianceDocument& data);

}  // namespace vprbench::report
