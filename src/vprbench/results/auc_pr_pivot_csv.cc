#include "vprbench/results/auc_pr_pivot_csv.h"

#include <fstream>
#include <sstream>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/text_fields.h"
#include "vprbench/results/metric_table.h"

namespace vprbench::results {

AucPrPivot auc_pr_pivot_of(const ResultsDocument& document) {
  AucPrPivot table;
  table.techniques = document.techniques();
  table.datasets = document.datasets();
  const MetricColumn& auc_pr = metric_column(MetricId::kAucPr);
  for (const auto& dataset : table.datasets) {
    std::vector<std::optional<double>> row;
    for (const auto& technique : table.techniques) {
      const RunRecord* run = document.find(dataset, technique);
      row.push_back(run ? auc_pr.get(*run).value : std::nullopt);
    }
    table.auc_pr.push_back(std::move(row));
  }
  return table;
}

void write_auc_pr_pivot_csv(const std::filesystem::path& file, const AucPrPivot& table) {
  std::ostringstream out;
  out.precision(10);
  out << "dataset";
  for (const auto& t : table.techniques) out << ',' << t;
  out << '\n';
  for (std::size_t d = 0; d < table.datasets.size(); ++d) {
    out << table.datasets[d];
    for (const auto& cell : table.auc_pr[d]) {
      out << ',';
      if (cell) out << *cell;
    }
    out << '\n';
  }
  write_file_atomically(file, out.str());
}

AucPrPivot read_auc_pr_pivot_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open");
  AucPrPivot table;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto fields = split_fields(line);
    const auto bad = [&](const std::string& what) {
      return Error(file.string() + ": line " + std::to_string(line_no) + ": " + what);
    };
    if (line_no == 1) {
      if (fields.empty() || fields[0] != "dataset") throw bad("expected a header starting with \"dataset\"");
      table.techniques.assign(fields.begin() + 1, fields.end());
      continue;
    }
    if (line.empty()) continue;
    if (fields.size() != table.techniques.size() + 1)
      throw bad("expected " + std::to_string(table.techniques.size() + 1) + " fields, got " +
                std::to_string(fields.size()));
    table.datasets.push_back(fields[0]);
    std::vector<std::optional<double>> row;
    for (std::size_t i = 1; i < fields.size(); ++i) {
      if (fields[i].empty()) {
        row.emplace_back();
        continue;
      }
      const auto v = parse_number(fields[i]);
      if (!v) throw bad("\"" + fields[i] + "\" is not a number");
      row.push_back(*v);
    }
    table.auc_pr.push_back(std::move(row));
  }
  if (line_no == 0) throw Error(file.string() + ": empty file");
  return table;
}

}  // namespace vprbench::results
