#include "vprbench/pipeline/invariance_console.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "vprbench/core/number_text.h"
#include "vprbench/core/text_table.h"

namespace vprbench::pipeline {

namespace {

// A name from a file (a label, an axis) on one console line: control characters become spaces.
std::string one_line(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return text;
}

// Two decimals, or what the value is when it is not a number.
std::string two_decimals(double v) { return std::isfinite(v) ? fixed_text(v, 2) : number_text(v); }

std::string abc_text(const results::InvarianceAxisResult& axis) {
  std::string text = two_decimals(axis.area_between);
  return text.append(" of ").append(std::to_string(axis.points.size()));
}

std::string value_with_unit(double value, const std::string& unit) {
  std::string text = number_text(value);
  if (!unit.empty()) text.append(" ").append(one_line(unit));
  return text;
}

}  // namespace

std::string limit_text(const results::InvarianceAxisResult& axis) {
  if (!axis.limit || *axis.limit >= axis.points.size()) return "none";
  const results::InvariancePoint& p = axis.points[*axis.limit];
  const std::string value = value_with_unit(p.value, axis.unit);
  std::string text = "at ";
  if (p.label.empty()) return text.append(value);
  return text.append(one_line(p.label)).append(" (").append(value).append(")");
}

std::string invariance_run_line(const results::InvarianceRun& run, std::size_t index, std::size_t total,
                                double seconds) {
  // Appended piece by piece: GCC 12 gives a false -Wrestrict on "literal" + std::string temporaries.
  std::string line = "[";
  line.append(std::to_string(index)).append("/").append(std::to_string(total)).append("] ");
  line.append(one_line(run.set)).append(" x ").append(one_line(run.technique.name)).append(":");
  for (std::size_t i = 0; i < run.axes.size(); ++i) {
    const auto& axis = run.axes[i];
    line.append(i ? "; " : " ").append(one_line(axis.axis)).append(" ABC ").append(abc_text(axis));
    line.append(", limit ").append(limit_text(axis));
  }
  return line.append(" (").append(fixed_text(seconds, 2)).append(" s)");
}

std::string invariance_table(const results::InvarianceDocument& document, const std::string& set) {
  std::string out = one_line(set);
  for (const auto& facts : document.sets)
    if (facts.name == set) {
      out.append(" (")
          .append(one_line(facts.layout))
          .append(", ")
          .append(std::to_string(facts.images))
          .append(" images");
      if (facts.missing_images) out.append(", ").append(std::to_string(facts.missing_images)).append(" missing");
      out.append(")");
    }
  out += '\n';

  bool shoelace = false;
  for (const auto& run : document.runs)
    for (const auto& axis : run.axes) shoelace |= run.set == set && axis.shoelace.has_value();
  std::vector<std::vector<std::string>> rows{{"technique", "axis", "ABC", "limit"}};
  if (shoelace) rows.front().push_back("shoelace");
  for (const auto& run : document.runs) {
    if (run.set != set) continue;
    for (const auto& axis : run.axes) {
      rows.push_back({one_line(run.technique.name), one_line(axis.axis), abc_text(axis), limit_text(axis)});
      if (shoelace) rows.back().push_back(axis.shoelace ? two_decimals(*axis.shoelace) : "—");
    }
  }
  return out.append(text_table(rows, "  "));
}

}  // namespace vprbench::pipeline
