#include "vprbench/report/provenance_table.h"

#include "vprbench/core/version.h"
#include "vprbench/report/html_text.h"

namespace vprbench::report {

std::string info_row_html(const std::string& key, const std::string& value_html) {
  return "<tr><th>" + html_escape(key) + "</th><td>" + value_html + "</td></tr>\n";
}

std::string provenance_table_html(const ProvenanceFacts& facts) {
  const auto or_unknown = [](const std::string& s) { return html_escape(s.empty() ? "unknown" : s); };
  std::string h = "<div class=\"tablebox\">\n<table class=\"info\">\n";
  h += info_row_html("vprbench version (" + facts.source + ")", or_unknown(facts.vprbench_version));
  h += info_row_html("vprbench version (report)", html_escape(kVersion));
  h += info_row_html("Created (UTC)", or_unknown(facts.created_utc));
  h += info_row_html("Protocol", or_unknown(facts.protocol));
  h += info_row_html("Command",
                     facts.command.empty() ? "—" : "<span class=\"mono\">" + html_escape(facts.command) + "</span>");
  std::string machine;
  for (const auto& [key, value] : facts.machine.items())
    machine +=
        html_escape(key) + ": " + html_escape(value.is_string() ? value.get<std::string>() : value.dump()) + "<br>";
  h += info_row_html("Machine", machine.empty() ? "unknown" : machine);
  return h + "</table></div>\n";
}

}  // namespace vprbench::report
