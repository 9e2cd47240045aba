#include "vprbench/results/timing_csv.h"

#include <fstream>
#include <sstream>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/csv_cells.h"
#include "vprbench/io/text_fields.h"

namespace vprbench::results {

namespace {

const std::vector<std::string> kTimingCsvColumns{
    "technique", "z",       "measured_s_median", "measured_s_min", "measured_s_max", "model_s",
    "ratio",     "repeats", "distinct",          "real",           "cpu_s_median"};

// Splits one line, honouring quoted cells. Throws on an unterminated quote.
std::vector<std::string> timing_csv_fields(const std::string& line, const std::string& where) {
  auto cells = split_csv_line(line);
  if (!cells) throw Error(where + ": unterminated quote");
  return std::move(*cells);
}

}  // namespace

void write_timing_csv(const TimingDocument& document, const std::filesystem::path& file) {
  std::string text;
  for (std::size_t i = 0; i < kTimingCsvColumns.size(); ++i) text.append(i ? "," : "").append(kTimingCsvColumns[i]);
  text += '\n';
  for (const auto& run : document.runs)
    for (const auto& p : run.points) {
      text.append(csv_cell(run.technique)).append(",").append(std::to_string(p.z));
      for (const double v : {p.median_s, p.min_s, p.max_s, p.model_s, p.ratio})
        text.append(",").append(exact_number_text(v));
      text.append(",").append(std::to_string(p.samples_s.size()));
      text.append(",").append(std::to_string(p.distinct));
      text.append(",").append(std::to_string(p.real));
      text.append(",").append(exact_number_text(p.cpu_median_s)).append("\n");
    }
  write_file_atomically(file, text);
}

std::vector<TimingCsvRow> read_timing_csv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open");
  std::vector<TimingCsvRow> rows;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = file.string() + ":" + std::to_string(line_no);
    if (trim_field(line).empty()) continue;
    const auto fields = timing_csv_fields(line, where);
    if (fields.size() != kTimingCsvColumns.size())
      throw Error(where + ": expected " + std::to_string(kTimingCsvColumns.size()) + " fields, found " +
                  std::to_string(fields.size()));
    if (line_no == 1) {
      for (std::size_t i = 0; i < fields.size(); ++i)
        if (trim_field(fields[i]) != kTimingCsvColumns[i])
          throw Error(where + ": column " + std::to_string(i + 1) + " is \"" + fields[i] + "\", expected \"" +
                      kTimingCsvColumns[i] + "\"");
      continue;
    }
    const auto count_at = [&](std::size_t i) {
      const auto v = parse_integer(trim_field(fields[i]));
      if (!v || *v < 0) throw Error(where + ": " + kTimingCsvColumns[i] + ": not a non-negative integer");
      return static_cast<std::size_t>(*v);
    };
    const auto number_at = [&](std::size_t i) {
      const auto v = parse_number(trim_field(fields[i]));
      if (!v) throw Error(where + ": " + kTimingCsvColumns[i] + ": not a number");
      return *v;
    };
    TimingCsvRow row;
    row.technique = fields[0];
    row.z = count_at(1);
    row.median_s = number_at(2);
    row.min_s = number_at(3);
    row.max_s = number_at(4);
    row.model_s = number_at(5);
    row.ratio = number_at(6);
    row.repeats = count_at(7);
    row.distinct = count_at(8);
    row.real = count_at(9);
    row.cpu_median_s = number_at(10);
    rows.push_back(std::move(row));
  }
  if (line_no == 0) throw Error(file.string() + ": empty (expected a header line)");
  return rows;
}

}  // namespace vprbench::results
