#include "vprbench/results/per_query_csv.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <type_traits>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/text_fields.h"

namespace vprbench::results {

namespace {

const char* const kHeader = "query,top1_ref,score,correct,ground_truth,top_refs,top_scores,ground_truth_ranks";

void put_score(std::ostream& out, double v) {
  if (std::isfinite(v))
    out << v;
  else
    out << (std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
}

template <class T>
void put_list(std::ostream& out, const std::vector<T>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out << ' ';
    if constexpr (std::is_floating_point_v<T>)
      put_score(out, values[i]);
    else
      out << values[i];
  }
}

}  // namespace

std::vector<PerQueryRow> per_query_rows(const std::vector<QueryRanking>& rankings, const GroundTruth& gt,
                                        std::size_t top_k) {
  std::vector<PerQueryRow> rows;
  rows.reserve(rankings.size());
  for (std::size_t q = 0; q < rankings.size(); ++q) {
    const auto& r = rankings[q];
    const std::size_t k = std::min(top_k, r.top_refs.size());
    rows.push_back(
        {q, r.top1_ref, std::isfinite(r.top1_score) ? r.top1_score : std::nan(""),
         r.top1_ref >= 0 && gt.contains(q, r.top1_ref), gt.refs[q],
         std::vector<int>(r.top_refs.begin(), r.top_refs.begin() + static_cast<std::ptrdiff_t>(k)),
         std::vector<double>(r.top_scores.begin(),
                             r.top_scores.begin() + static_cast<std::ptrdiff_t>(std::min(k, r.top_scores.size()))),
         r.gt_ranks.size() == gt.refs[q].size() ? std::optional(r.gt_ranks) : std::nullopt});
  }
  return rows;
}

void write_per_query_csv(const std::filesystem::path& file, const std::vector<PerQueryRow>& rows) {
  std::ostringstream out;
  out.precision(17);
  out << kHeader << '\n';
  for (const auto& row : rows) {
    out << row.query << ',' << row.top1_ref << ',';
    put_score(out, std::isfinite(row.score) ? row.score : std::nan(""));
    out << ',' << (row.correct ? 1 : 0) << ',';
    put_list(out, row.ground_truth);
    out << ',';
    put_list(out, row.top_refs);
    out << ',';
    put_list(out, row.top_scores);
    out << ',';
    if (row.ground_truth_ranks) put_list(out, *row.ground_truth_ranks);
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
    if (fields.size() > 5) {
      std::stringstream refs(fields[5]);
      for (std::string r; refs >> r;) {
        if (!(v = parse_integer(r)) || *v < 0 || *v > INT32_MAX)
          throw bad("top_refs entry \"" + r + "\" is not an index");
        row.top_refs.push_back(static_cast<int>(*v));
      }
    }
    if (fields.size() > 6) {
      std::stringstream scores(fields[6]);
      for (std::string t; scores >> t;) {
        const auto number = parse_number(t);
        if (!number) throw bad("top_scores entry \"" + t + "\" is not a number");
        row.top_scores.push_back(*number);
      }
      if (row.top_scores.size() != row.top_refs.size())
        throw bad("top_refs and top_scores differ in length (" + std::to_string(row.top_refs.size()) + " vs " +
                  std::to_string(row.top_scores.size()) + ")");
    }
    // An empty field is no ranks for a query with ground truth (not recorded), and none needed for a true negative.
    if (fields.size() > 7 && !(fields[7].empty() && !row.ground_truth.empty())) {
      std::stringstream ranks(fields[7]);
      std::vector<std::size_t> parsed;
      for (std::string t; ranks >> t;) {
        if (!(v = parse_integer(t)) || *v < 0) throw bad("ground_truth_ranks entry \"" + t + "\" is not a rank");
        parsed.push_back(static_cast<std::size_t>(*v));
      }
      if (parsed.size() != row.ground_truth.size())
        throw bad("ground_truth_ranks holds " + std::to_string(parsed.size()) + " ranks for " +
                  std::to_string(row.ground_truth.size()) + " ground-truth refs");
      if (!std::is_sorted(parsed.begin(), parsed.end())) throw bad("ground_truth_ranks is not ascending");
      row.ground_truth_ranks = std::move(parsed);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace vprbench::results
