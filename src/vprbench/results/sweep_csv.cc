#include "vprbench/results/sweep_csv.h"

#include <algorithm>
#include <fstream>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/csv_cells.h"
#include "vprbench/io/text_fields.h"

namespace vprbench::results {

namespace {

const std::vector<std::string> kParamSweepCsvTail{
    "auc_pr",           "recall_at_1",        "descriptor_bytes", "descriptor_dims",
    "descriptor_dtype", "encode_s_per_image", "match_s_per_pair", "spec"};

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
  for (const auto& c : kParamSweepCsvTail) out.append(",").append(c);
  out += '\n';
  for (const auto& p : document.points) {
    out.append(csv_cell(p.run));
    for (const auto& v : p.values) out.append(",").append(csv_cell(v));
    out.append(",").append(param_sweep_number_cell(p.auc_pr));
    out.append(",").append(param_sweep_number_cell(p.recall_at_1));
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
      // The header: run, the parameters, then the fixed tail.
      if (f.size() < kParamSweepCsvTail.size() + 2 || f.front() != "run" ||
          !std::equal(kParamSweepCsvTail.begin(), kParamSweepCsvTail.end(),
                      f.end() - static_cast<long>(kParamSweepCsvTail.size())))
        throw bad(
            "expected the header run,<parameters...>,auc_pr,recall_at_1,descriptor_bytes,descriptor_dims,"
            "descriptor_dtype,encode_s_per_image,match_s_per_pair,spec");
      out.parameters.assign(f.begin() + 1, f.end() - static_cast<long>(kParamSweepCsvTail.size()));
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
    p.auc_pr = number_at(at++);
    p.recall_at_1 = number_at(at++);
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
