#include "vprbench/results/sweep_csv.h"

#include <algorithm>
#include <fstream>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/csv_cells.h"
#include "vprbench/io/text_fields.h"
#include "vprbench/results/metric_table.h"

namespace vprbench::results {

namespace {

// After run, the parameters and the metrics (by their table keys): the descriptor and timing columns.
const std::vector<std::string>& param_sweep_csv_tail() {
  static const std::vector<std::string> tail{metric_column(MetricId::kDescriptorBytes).key,
                                             "descriptor_dims",
                                             "descriptor_dtype",
                                             "encode_s_per_image",
                                             "match_s_per_pair",
                                             "spec"};
  return tail;
}

std::string param_sweep_number_cell(const std::optional<double>& v) {
  return v ? exact_number_text(*v) : std::string();
}
std::string param_sweep_count_cell(const std::optional<std::size_t>& v) {
  return v ? std::to_string(*v) : std::string();
}

}  // namespace

void write_sweep_csv(const SweepDocument& document, const std::filesystem::path& file) {
  std::string out = "run";
  for (const auto& p : document.parameters) out.append(",").append(csv_cell(p));
  for (const auto& m : document.metrics) out.append(",").append(column_of(m).key);
  for (const auto& c : param_sweep_csv_tail()) out.append(",").append(c);
  out += '\n';
  for (const auto& p : document.points) {
    out.append(csv_cell(p.run));
    for (const auto& v : p.values) out.append(",").append(csv_cell(v));
    for (std::size_t i = 0; i < document.metrics.size(); ++i)
      out.append(",").append(param_sweep_number_cell(i < p.metrics.size() ? p.metrics[i] : std::nullopt));
    out.append(",").append(param_sweep_count_cell(p.bytes));
    out.append(",").append(param_sweep_count_cell(p.dims));
    out.append(",").append(csv_cell(p.dtype));
    out.append(",").append(param_sweep_number_cell(p.encode_s));
    out.append(",").append(param_sweep_number_cell(p.match_s));
    out.append(",").append(csv_cell(p.spec));
    out += '\n';
  }
  write_file_atomically(file, out);
}

SweepCsv read_sweep_csv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open (run `vprbench sweep --out DIR` first)");
  SweepCsv out;
  std::string line;
  std::size_t number = 0, width = 0;
  while (std::getline(in, line)) {
    ++number;
    if (trim_field(line).empty()) continue;
    const auto bad = [&](const std::string& what) {
      return Error(file.string() + ": line " + std::to_string(number) + ": " + what);
    };
    const auto cells = split_csv_line(line);
    if (!cells) throw bad("a quoted cell is not closed");
    const auto& f = *cells;
    if (width == 0) {
      // The header: run, the parameters, the metrics (keys of the metric table), then the fixed tail.
      const auto& tail = param_sweep_csv_tail();
      std::string expected = "run,<parameters...>,<metric keys...>";
      for (const auto& c : tail) expected.append(",").append(c);
      if (f.size() < tail.size() + 2 || f.front() != "run" ||
          !std::equal(tail.begin(), tail.end(), f.end() - static_cast<long>(tail.size())))
        throw bad("expected the header " + expected);
      const std::vector<std::string> middle(f.begin() + 1, f.end() - static_cast<long>(tail.size()));
      std::size_t first_metric = middle.size();
      while (first_metric > 0) {
        try {
          (void)metric_ref_of_key(middle[first_metric - 1], "");
        } catch (const Error&) {
          break;
        }
        --first_metric;
      }
      out.parameters.assign(middle.begin(), middle.begin() + static_cast<long>(first_metric));
      for (std::size_t i = first_metric; i < middle.size(); ++i)
        out.metrics.push_back(metric_ref_of_key(middle[i], ""));
      if (out.parameters.empty()) throw bad("expected the header " + expected + " (no parameter column)");
      width = f.size();
      continue;
    }
    if (f.size() != width) throw bad("expected " + std::to_string(width) + " fields, got " + std::to_string(f.size()));
    std::size_t at = 0;
    const auto number_at = [&](std::size_t i) -> std::optional<double> {
      if (f[i].empty()) return std::nullopt;
      const auto v = parse_number(f[i]);
      if (!v) throw bad("\"" + f[i] + "\" is not a number");
      return v;
    };
    const auto count_at = [&](std::size_t i) -> std::optional<std::size_t> {
      if (f[i].empty()) return std::nullopt;
      const auto v = parse_integer(f[i]);
      if (!v || *v < 0) throw bad("\"" + f[i] + "\" is not a non-negative integer");
      return static_cast<std::size_t>(*v);
    };
    SweepPoint p;
    p.run = f[at++];
    if (p.run.empty()) throw bad("empty run name");
    for (std::size_t i = 0; i < out.parameters.size(); ++i) p.values.push_back(f[at++]);
    for (std::size_t i = 0; i < out.metrics.size(); ++i) p.metrics.push_back(number_at(at++));
    p.bytes = count_at(at++);
    p.dims = count_at(at++);
    p.dtype = f[at++];
    p.encode_s = number_at(at++);
    p.match_s = number_at(at++);
    p.spec = f[at++];
    out.points.push_back(std::move(p));
  }
  if (width == 0) throw Error(file.string() + ": empty (no header)");
  return out;
}

}  // namespace vprbench::results
