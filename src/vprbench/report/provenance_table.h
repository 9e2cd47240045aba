#pragma once
// The first table of "How these results were made", shared by the evaluation (results.json) and the invariance
// analysis (invariance.json): the vprbench version that wrote the document and the one drawing the report,
// when, under which protocol, by which command, on which machine.
#include <string>

#include <nlohmann/json.hpp>

namespace vprbench::report {

struct ProvenanceFacts {
  std::string source;  // the document, as the version row names it: "results", "invariance.json"
  std::string vprbench_version, created_utc, protocol, command;
  nlohmann::json machine = nlohmann::json::object();
};

// One row of an info table: the key escaped, the value already HTML.
std::string info_row_html(const std::string& key, const std::string& value_html);

// The table in a sideways-scrolling box; unknown values read "unknown" (the command "—").
std::string provenance_table_html(const ProvenanceFacts& facts);

}  // namespace vprbench::report
