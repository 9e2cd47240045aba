#include "vprbench/results/invariance_csv.h"

#include <fstream>
#include <sstream>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/csv_cells.h"
#include "vprbench/io/text_fields.h"

namespace vprbench::results {

namespace {

// clang-format off
const std::vector<std::string> kColumns{
    "set", "technique", "axis", "unit", "value", "label", "same", "different", "margin", "same_raw",
    "different_raw", "same_missing", "different_missing"};
// clang-format on

// Numbers keep full precision and read back exactly; a non-finite one is "nan", "inf" or "-inf" (pandas
// reads all three).
std::string number_cell(double v) { return exact_number_text(v); }

// One CSV record, honouring quoted cells (which may span lines), with the line it started on.
struct Record {
  std::vector<std::string> fields;
  std::size_t line = 0;
};

// Splits the whole file into records; a blank line is skipped. Throws on an unterminated quote.
std::vector<Record> split_records(const std::string& text, const std::string& file) {
  std::vector<Record> records;
  Record current{{std::string()}, 1};
  std::size_t line = 1;
  bool quoted = false, any = false;
  const auto finish = [&] {
    if (any) records.push_back(std::move(current));
    current = Record{{std::string()}, line};
    any = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        current.fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        current.fields.back() += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      current.fields.emplace_back();
      any = true;
    } else if (c == '\n') {
      ++line;
      finish();
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      // CRLF: the '\n' ends the record.
    } else {
      current.fields.back() += c;
      any = true;
    }
  }
  if (quoted)
    throw Error(file + ": line " + std::to_string(current.line) + ": a quoted cell is not closed before the end");
  finish();
  return records;
}

}  // namespace

void write_invariance_csv(const InvarianceDocument& document, const std::filesystem::path& file) {
  std::string out;
  for (std::size_t i = 0; i < kColumns.size(); ++i) out.append(i ? "," : "").append(kColumns[i]);
  out += '\n';
  for (const auto& run : document.runs) {
    for (const auto& axis : run.axes) {
      for (const auto& p : axis.points) {
        out.append(csv_cell(run.set)).append(",");
        out.append(csv_cell(run.technique.name)).append(",");
        out.append(csv_cell(axis.axis)).append(",");
        out.append(csv_cell(axis.unit)).append(",");
        out.append(number_cell(p.value)).append(",");
        out.append(csv_cell(p.label)).append(",");
        out.append(number_cell(p.same)).append(",");
        out.append(number_cell(p.different)).append(",");
        out.append(number_cell(p.margin)).append(",");
        out.append(number_cell(p.same_raw)).append(",");
        out.append(number_cell(p.different_raw)).append(",");
        out.append(p.same_missing ? "1" : "0").append(",");
        out.append(p.different_missing ? "1" : "0").append("\n");
      }
    }
  }
  write_file_atomically(file, out);
}

std::vector<InvarianceCsvRow> read_invariance_csv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  const auto records = split_records(text.str(), file.string());
  if (records.empty()) throw Error(file.string() + ": empty file (expected a header line)");

  std::string header;
  for (std::size_t i = 0; i < kColumns.size(); ++i) header.append(i ? "," : "").append(kColumns[i]);
  if (records.front().fields != kColumns)
    throw Error(file.string() + ": line " + std::to_string(records.front().line) + ": expected the header " + header);

  std::vector<InvarianceCsvRow> rows;
  for (std::size_t r = 1; r < records.size(); ++r) {
    const Record& record = records[r];
    const auto bad = [&](const std::string& what) {
      return Error(file.string() + ": line " + std::to_string(record.line) + ": " + what);
    };
    const auto& f = record.fields;
    if (f.size() != kColumns.size())
      throw bad("expected " + std::to_string(kColumns.size()) + " fields (" + header + "), got " +
                std::to_string(f.size()));
    const auto number = [&](std::size_t i) {
      const auto v = parse_number(trim_field(f[i]));
      if (!v) throw bad(kColumns[i] + " \"" + f[i] + "\" is not a number");
      return *v;
    };
    const auto flag = [&](std::size_t i) {
      const std::string_view cell = trim_field(f[i]);
      if (cell == "1" || cell == "true" || cell == "True") return true;
      if (cell == "0" || cell == "false" || cell == "False") return false;
      throw bad(kColumns[i] + " \"" + f[i] + "\" is not 0 or 1");
    };
    InvarianceCsvRow row;
    row.set = f[0];
    row.technique = f[1];
    row.axis = f[2];
    row.unit = f[3];
    if (row.set.empty() || row.technique.empty() || row.axis.empty()) throw bad("empty set, technique or axis name");
    row.point.value = number(4);
    row.point.label = f[5];
    row.point.same = number(6);
    row.point.different = number(7);
    row.point.margin = number(8);
    row.point.same_raw = number(9);
    row.point.different_raw = number(10);
    row.point.same_missing = flag(11);
    row.point.different_missing = flag(12);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace vprbench::results
