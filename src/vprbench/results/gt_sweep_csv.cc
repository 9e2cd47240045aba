#include "vprbench/results/gt_sweep_csv.h"

#include "vprbench/results/metric_table.h"

#include <fstream>
#include <sstream>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/csv_cells.h"
#include "vprbench/io/text_fields.h"

namespace vprbench::results {

namespace {

std::string gt_sweep_csv_metric(const MetricValue& v) { return v.value ? exact_number_text(*v.value) : ""; }

}  // namespace

std::optional<double> GtSweepCsvRow::value(const MetricRef& metric) const {
  const std::size_t i = index_of(metrics, metric);
  return i < values.size() ? values[i] : std::nullopt;
}

std::vector<std::string> gt_sweep_csv_columns(const GtSweepDocument& document) {
  std::vector<std::string> columns{"orientation", "tolerance", "technique"};
  for (const auto& m : document.metrics) columns.push_back(column_of(m).key);
  return columns;
}

void write_gt_sweep_csv(const GtSweepDocument& document, const std::filesystem::path& file) {
  std::string out;
  const auto columns = gt_sweep_csv_columns(document);
  for (std::size_t i = 0; i < columns.size(); ++i) out.append(i ? "," : "").append(columns[i]);
  out += '\n';
  for (const auto& o : document.orientations)
    for (const auto& level : o.levels)
      for (std::size_t t = 0; t < level.scores.size() && t < document.techniques.size(); ++t) {
        const auto& s = level.scores[t];
        out.append(csv_cell(o.name)).append(",").append(level.tolerance_text()).append(",");
        out.append(csv_cell(document.techniques[t].name)).append(",");
        for (std::size_t m = 0; m < document.metrics.size(); ++m)
          out.append(m ? "," : "").append(gt_sweep_csv_metric(m < s.values.size() ? s.values[m] : MetricValue{}));
        out += '\n';
      }
  write_file_atomically(file, out);
}

std::vector<GtSweepCsvRow> read_gt_sweep_csv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open (run `vprbench gt-sweep --out DIR` first)");
  const auto fail = [&](std::size_t line, const std::string& what) {
    throw Error(file.string() + ": line " + std::to_string(line) + ": " + what);
  };
  std::vector<std::string> columns{"orientation", "tolerance", "technique"};
  std::vector<MetricRef> metrics;
  std::vector<GtSweepCsvRow> rows;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (trim_field(line).empty()) continue;
    const auto cells = split_csv_line(line);
    if (!cells) fail(number, "a quoted cell is not closed");
    if (number == 1) {
      if (cells->size() < 4)
        fail(number, std::to_string(cells->size()) +
                         " cells, expected at least 4 (orientation, tolerance, technique, then the metric keys)");
      for (std::size_t i = 0; i < columns.size(); ++i)
        if (trim_field((*cells)[i]) != columns[i])
          fail(number,
               "header cell " + std::to_string(i + 1) + " is \"" + (*cells)[i] + "\", expected \"" + columns[i] + "\"");
      for (std::size_t i = columns.size(); i < cells->size(); ++i) {
        try {
          metrics.push_back(
              metric_ref_of_key(std::string(trim_field((*cells)[i])), "header cell " + std::to_string(i + 1)));
        } catch (const Error& e) {
          fail(number, e.what());
        }
        columns.push_back(std::string(trim_field((*cells)[i])));
      }
      continue;
    }
    if (cells->size() != columns.size())
      fail(number, std::to_string(cells->size()) + " cells, expected " + std::to_string(columns.size()));
    GtSweepCsvRow row;
    row.orientation = (*cells)[0];
    if (row.orientation != "original" && row.orientation != "swapped")
      fail(number, "orientation \"" + row.orientation + "\" is not original or swapped");
    if ((*cells)[1] != "given") {
      const auto k = parse_integer((*cells)[1]);
      if (!k || *k < 0 || *k > 1000000) fail(number, "tolerance \"" + (*cells)[1] + "\" is not given or 0..1000000");
      row.tolerance = static_cast<int>(*k);
    }
    row.technique = (*cells)[2];
    if (row.technique.empty()) fail(number, "empty technique name");
    row.metrics = metrics;
    for (std::size_t i = 0; i < metrics.size(); ++i) {
      const std::string& cell = (*cells)[3 + i];
      row.values.emplace_back();
      if (cell.empty()) continue;
      const auto v = parse_number(cell);
      if (!v) fail(number, columns[3 + i] + " \"" + cell + "\" is not a number");
      row.values.back() = *v;
    }
    rows.push_back(std::move(row));
  }
  if (number == 0) throw Error(file.string() + ": empty (expected the header line)");
  return rows;
}

}  // namespace vprbench::results
