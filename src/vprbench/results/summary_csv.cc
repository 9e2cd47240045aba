#include "vprbench/results/summary_csv.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/csv_cells.h"
#include "vprbench/io/text_fields.h"
#include "vprbench/results/metric_table.h"

namespace vprbench::results {

namespace {

const std::vector<std::string> kNameColumns{"dataset", "technique", "protocol"};

}  // namespace

Summary summary_of(const ResultsDocument& document) {
  std::vector<MetricColumn> columns = stored_metrics();
  std::set<int> ns;
  for (const auto& run : document.runs)
    for (const auto& [n, value] : run.metrics.recall_at_n) ns.insert(n);
  for (const int n : ns) columns.push_back(recall_at_column(n));
  for (const MetricId id : {MetricId::kEncodeTime, MetricId::kMatchTime, MetricId::kDescriptorBytes})
    columns.push_back(metric_column(id));

  Summary summary;
  for (const auto& column : columns) summary.value_columns.push_back(column.key);
  // Then each bootstrap interval (statistics on) as <key>_lower, <key>_upper, in the order of the columns above.
  std::vector<std::string> interval_keys;
  for (const auto& column : columns)
    for (const auto& run : document.runs)
      if (run.intervals.count(column.key)) {
        interval_keys.push_back(column.key);
        break;
      }
  for (const auto& key : interval_keys) {
    summary.value_columns.push_back(key + "_lower");
    summary.value_columns.push_back(key + "_upper");
  }
  for (const auto& run : document.runs) {
    SummaryRow row{run.dataset.name, run.technique.name, run.protocol, {}};
    for (const auto& column : columns) row.values[column.key] = column.get(run).value;
    for (const auto& key : interval_keys) {
      const auto it = run.intervals.find(key);
      const bool finite =
          it != run.intervals.end() && std::isfinite(it->second.lower) && std::isfinite(it->second.upper);
      row.values[key + "_lower"] = finite ? std::optional(it->second.lower) : std::nullopt;
      row.values[key + "_upper"] = finite ? std::optional(it->second.upper) : std::nullopt;
    }
    summary.rows.push_back(std::move(row));
  }
  return summary;
}

void write_summary_csv(const std::filesystem::path& file, const Summary& summary) {
  std::ostringstream out;
  out.precision(17);
  for (const auto& name : kNameColumns) out << (name == kNameColumns.front() ? "" : ",") << name;
  for (const auto& key : summary.value_columns) out << ',' << key;
  out << '\n';
  for (const auto& row : summary.rows) {
    out << csv_cell(row.dataset) << ',' << csv_cell(row.technique) << ',' << csv_cell(row.protocol);
    for (const auto& key : summary.value_columns) {
      out << ',';
      const auto it = row.values.find(key);
      if (it != row.values.end() && it->second) out << *it->second;
    }
    out << '\n';
  }
  write_file_atomically(file, out.str());
}

Summary read_summary_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open");
  Summary summary;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto bad = [&](const std::string& what) {
      return Error(file.string() + ": line " + std::to_string(line_no) + ": " + what);
    };
    const auto cells = split_csv_line(line);
    if (!cells) throw bad("a quoted cell is not closed");
    const std::vector<std::string>& fields = *cells;
    if (line_no == 1) {
      if (fields.size() < kNameColumns.size() || !std::equal(kNameColumns.begin(), kNameColumns.end(), fields.begin()))
        throw bad("expected a header starting with dataset,technique,protocol");
      summary.value_columns.assign(fields.begin() + static_cast<std::ptrdiff_t>(kNameColumns.size()), fields.end());
      continue;
    }
    if (line.empty()) continue;
    if (fields.size() != kNameColumns.size() + summary.value_columns.size())
      throw bad("expected " + std::to_string(kNameColumns.size() + summary.value_columns.size()) + " fields, got " +
                std::to_string(fields.size()));
    SummaryRow row{fields[0], fields[1], fields[2], {}};
    for (std::size_t i = 0; i < summary.value_columns.size(); ++i) {
      const std::string& cell = fields[kNameColumns.size() + i];
      if (cell.empty()) {
        row.values[summary.value_columns[i]] = std::nullopt;
        continue;
      }
      const auto v = parse_number(cell);
      if (!v) throw bad(summary.value_columns[i] + " \"" + cell + "\" is not a number");
      row.values[summary.value_columns[i]] = *v;
    }
    summary.rows.push_back(std::move(row));
  }
  if (line_no == 0) throw Error(file.string() + ": empty file");
  return summary;
}

}  // namespace vprbench::results
