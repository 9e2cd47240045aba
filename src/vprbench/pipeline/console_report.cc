#include "vprbench/pipeline/console_report.h"

#include <algorithm>
#include <vector>

#include "vprbench/core/number_text.h"
#include "vprbench/core/text_table.h"
#include "vprbench/pipeline/console_cells.h"
#include "vprbench/results/metric_table.h"

namespace vprbench::pipeline {

namespace {

// AUC-PR and the field's usual R@1/5/10/20.
std::vector<results::MetricRef> console_metrics() {
  std::vector<results::MetricRef> metrics{results::MetricRef::of(results::MetricId::kAucPr)};
  for (const int n : {1, 5, 10, 20}) metrics.push_back(results::MetricRef::recall_at(n));
  return metrics;
}

}  // namespace

std::string run_line(const results::RunRecord& run, std::size_t index, std::size_t total, double seconds) {
  // Appended piece by piece: GCC 12 gives a false -Wrestrict on "literal" + std::string temporaries here.
  std::string line = "[";
  line.append(std::to_string(index)).append("/").append(std::to_string(total)).append("] ");
  line.append(run.dataset.name).append(" x ").append(run.technique.name).append(":");
  const auto metrics = console_metrics();
  const auto headers = metric_headers(metrics), cells = metric_cells(run, metrics, 4);
  for (std::size_t i = 0; i < metrics.size(); ++i)
    line.append(i ? ", " : " ").append(headers[i]).append(" ").append(cells[i]);
  return line + " (" + fixed_text(seconds, 2) + " s)";
}

std::string final_table(const results::ResultsDocument& document) {
  const auto metrics = console_metrics();
  const auto& encode = results::metric_column(results::MetricId::kEncodeTime);
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header{"dataset", "technique"};
  for (const auto& h : metric_headers(metrics)) header.push_back(h);
  header.push_back("t_e (ms)");
  rows.push_back(header);
  for (const auto& run : document.runs) {
    std::vector<std::string> row{run.dataset.name, run.technique.name};
    for (const auto& cell : metric_cells(run, metrics, 4)) row.push_back(cell);
    const MetricValue te = encode.get(run);
    row.push_back(te.value ? fixed_text(*te.value * 1e3, 2) : "—");
    rows.push_back(std::move(row));
  }
  return text_table(rows);
}

}  // namespace vprbench::pipeline
