#include "vprbench/results/per_query_csv.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/text_fields.h"

namespace vprbench::results {

namespace {

const char* const kHeader = "query,top1_ref,score,correct,ground_truth";

}  // namespace

std::vector<PerQueryRow> per_query_rows(const std::vector<QueryRanking>& rankings, const GroundTruth& gt) {
  std::vector<PerQueryRow> rows;
  rows.reserve(rankings.size());
  for (std::size_t q = 0; q < rankings.size(); ++q) {
    const auto& r = rankings[q];
    rows.push_back({q, r.top1_ref, std::isfinite(r.top1_score) ? r.top1_score : std::nan(""),
                    r.top1_ref >= 0 && gt.contains(q, r.top1_ref), gt.refs[q]});
  }
  return rows;
}

void write_per_query_csv(const std::filesystem::path& file, const std::vector<PerQueryRow>& rows) {
  std::ostringstream out;
  out.precision(17);
  out << kHeader << '\n';
  for (const auto& row : rows) {
    out << row.query << ',' << row.top1_ref << ',';
    if (std::isfinite(row.score))
      out << row.score;
    else
      out << "nan";
    out << ',' << (row.correct ? 1 : 0) << ',';
    for (std::size_t i = 0; i < row.ground_truth.size(); ++i) out << (i ? " " : "") << row.ground_truth[i];
    out << '\n';
  }
  write_file_atomically(file, out.str());
}

std::vector<PerQueryRow> read_per_query_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open");
  std::vector<PerQueryRow> rows;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_no == 1 || line.empty()) continue;  // header
    const auto bad = [&](const std::string& what) {
      return Error(file.string() + ": line " + std::to_string(line_no) + ": " + what);
    };
    const auto fields = split_fields(line);
    std::optional<std::int64_t> v;
    if (fields.size() < 4) throw bad(std::string("expected ") + kHeader);
    PerQueryRow row;
    if (!(v = parse_integer(fields[0])) || *v < 0) throw bad("query \"" + fields[0] + "\" is not an index");
    row.query = static_cast<std::size_t>(*v);
    if (!(v = parse_integer(fields[1])) || *v < -1 || *v > INT32_MAX)
      throw bad("top1_ref \"" + fields[1] + "\" is not an index");
    row.top1_ref = static_cast<int>(*v);
    std::string score = fields[2];
    std::transform(score.begin(), score.end(), score.begin(), [](unsigned char c) { return std::tolower(c); });
    if (score == "nan" || score.empty()) {
      row.score = std::nan("");
    } else if (const auto number = parse_number(score)) {
      row.score = *number;
    } else {
      throw bad("score \"" + fields[2] + "\" is not a number");
    }
    std::string c = fields[3];
    std::transform(c.begin(), c.end(), c.begin(), [](unsigned char ch) { return std::tolower(ch); });
    if (c == "1" || c == "true")
      row.correct = true;
    else if (c != "0" && c != "false")
      throw bad("correct \"" + fields[3] + "\" is not 0/1");
    if (fields.size() > 4) {
      std::stringstream refs(fields[4]);
      for (std::string r; refs >> r;) {
        if (!(v = parse_integer(r)) || *v > INT32_MAX) throw bad("ground_truth entry \"" + r + "\" is not an index");
        if (*v >= 0) row.ground_truth.push_back(static_cast<int>(*v));  // -1 = a true negative
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace vprbench::results
