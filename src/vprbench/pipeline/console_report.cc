#include "vprbench/pipeline/console_report.h"

#include <algorithm>
#include <vector>

#include "vprbench/core/number_text.h"
#include "vprbench/core/text_table.h"
#include "vprbench/results/metric_table.h"

namespace vprbench::pipeline {

namespace {

std::vector<results::MetricColumn> console_columns() {
  std::vector<results::MetricColumn> columns{results::metric_column(results::MetricId::kAucPr)};
  for (const int n : {1, 5, 10, 20}) columns.push_back(results::recall_at_column(n));
  return columns;
}

// "R@5" for "RecallRate@5": the console is narrow.
std::string short_label(const std::string& label) {
  const std::string long_form = "RecallRate@";
  return label.rfind(long_form, 0) == 0 ? "R@" + label.substr(long_form.size()) : label;
}

std::string value_or_dash(const MetricValue& v, int decimals) { return v.value ? fixed_text(*v.value, decimals) : "—"; }

}  // namespace

std::string run_line(const results::RunRecord& run, std::size_t index, std::size_t total, double seconds) {
  // Appended piece by piece: GCC 12 gives a false -Wrestrict on "literal" + std::string temporaries here.
  std::string line = "[";
  line.append(std::to_string(index)).append("/").append(std::to_string(total)).append("] ");
  line.append(run.dataset.name).append(" x ").append(run.technique.name).append(":");
  bool first = true;
  for (const auto& column : console_columns()) {
    line.append(first ? " " : ", ").append(short_label(column.label)).append(" ");
    line.append(value_or_dash(column.get(run), 4));
    first = false;
  }
  return line + " (" + fixed_text(seconds, 2) + " s)";
}

std::string final_table(const results::ResultsDocument& document) {
  const auto columns = console_columns();
  const auto& encode = results::metric_column(results::MetricId::kEncodeTime);
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header{"dataset", "technique"};
  for (const auto& c : columns) header.push_back(short_label(c.label));
  header.push_back("t_e (ms)");
  rows.push_back(header);
  for (const auto& run : document.runs) {
    std::vector<std::string> row{run.dataset.name, run.technique.name};
    for (const auto& c : columns) row.push_back(value_or_dash(c.get(run), 4));
    const MetricValue te = encode.get(run);
    row.push_back(te.value ? fixed_text(*te.value * 1e3, 2) : "—");
    rows.push_back(std::move(row));
  }
  return text_table(rows);
}

}  // namespace vprbench::pipeline
