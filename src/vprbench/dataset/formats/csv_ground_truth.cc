// ground_truth.csv: a header `query,refs`, then one row per query in order, refs space-separated; the
// VPR-Bench reference outputs ship one beside each ground_truth_new.npy.
#include <fstream>
#include <optional>
#include <string_view>
#include <vector>

#include "vprbench/dataset/formats/entries.h"
#include "vprbench/io/text_fields.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

GroundTruth read_csv(const GroundTruthFile& source, ListCleaner& cleaner) {
  const fs::path& file = source.path();
  std::ifstream in(file, std::ios::binary);
  if (!in) fail_file(file, "cannot open file");
  std::string line;
  std::size_t line_no = 0;
  bool header_seen = false;
  GroundTruth gt;
  std::vector<std::size_t> line_of_query;  // for naming both lines of a repeated query
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view text = trim_field(line);
    if (!header_seen) {
      std::string_view h = text;
      if (h.size() >= 3 && h.substr(0, 3) == "\xEF\xBB\xBF") h.remove_prefix(3);  // a UTF-8 BOM
      if (h != "query,refs") fail_file(file, "line 1: expected the header 'query,refs'");
      header_seen = true;
      continue;
    }
    if (text.empty()) continue;
    const auto where = "line " + std::to_string(line_no) + ": ";
    const auto comma = text.find(',');
    if (comma == std::string_view::npos) fail_file(file, where + "expected 'query,refs'");
    const auto query = parse_integer(trim_field(text.substr(0, comma)));
    if (!query)
      fail_file(file, where + "query '" + std::string(trim_field(text.substr(0, comma))) + "' is not an integer");
    const auto expected = static_cast<std::int64_t>(gt.refs.size());
    if (*query != expected) {
      // Rows 0..expected-1 were in order, so a smaller index is a repeat and a larger one skipped some.
      if (*query < 0) fail_file(file, where + "query " + std::to_string(*query) + " is negative");
      if (*query < expected)
        fail_file(file, "query " + std::to_string(*query) + " appears twice (lines " +
                            std::to_string(line_of_query[static_cast<std::size_t>(*query)]) + " and " +
                            std::to_string(line_no) + ")");
      fail_file(file, "query " + std::to_string(expected) + " missing (line " + std::to_string(line_no) +
                          " has query " + std::to_string(*query) + "; rows list queries 0..Q-1 in order)");
    }
    line_of_query.push_back(line_no);
    std::string_view refs = trim_field(text.substr(comma + 1));
    if (refs.size() >= 2 && refs.front() == '"' && refs.back() == '"')
      refs = trim_field(refs.substr(1, refs.size() - 2));
    std::vector<std::int64_t> raw;
    while (!refs.empty()) {
      const auto space = refs.find_first_of(" \t");
      const std::string_view token = refs.substr(0, space);
      const auto v = parse_integer(token);
      if (!v) fail_file(file, where + "ref '" + std::string(token) + "' is not an integer");
      raw.push_back(*v);
      refs = space == std::string_view::npos ? std::string_view() : trim_field(refs.substr(space));
    }
    gt.refs.push_back(cleaner.clean(static_cast<std::size_t>(*query), raw, /*minus_one_is_padding=*/false));
  }
  if (in.bad()) fail_file(file, "read error");
  if (!header_seen) fail_file(file, "empty file (expected the header 'query,refs')");
  return gt;
}

bool is_csv(const GroundTruthFile& file) { return file.extension() == ".csv"; }

}  // namespace

GroundTruthFormat csv_ground_truth() {
  return {"csv",
          "a header 'query,refs', then rows 'q,r1 r2 ...' for queries 0..Q-1 in order; '-1' or nothing: no match",
          {"ground_truth.csv"},
          is_csv,
          read_csv};
}

}  // namespace vprbench
