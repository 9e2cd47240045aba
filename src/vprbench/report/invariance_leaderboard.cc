#include "vprbench/report/invariance_leaderboard.h"

#include <cmath>
#include <limits>
#include <optional>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/report/html_text.h"
#include "vprbench/report/invariance_figures.h"

namespace vprbench::report {

namespace {

using results::InvarianceAxisResult;

InvarianceCell missing_cell(const std::string& why) { return {"", why, true, false}; }

// "21 deg", "-2 EV", "7" (no unit).
std::string step_text(double value, const std::string& unit) {
  std::string s = number_text(value);
  if (!unit.empty()) s.append(" ").append(unit);
  return s;
}

InvarianceCell cell_of(const InvarianceAxisResult& a, InvarianceColumnKind kind) {
  const std::size_t n = a.points.size();
  switch (kind) {
    case InvarianceColumnKind::kAreaBetween:
      if (!std::isfinite(a.area_between)) return missing_cell("not a finite number");
      return {fixed_text(a.area_between, 2) + " / " + std::to_string(n),
              "sum over the " + std::to_string(n) + " steps of same - different; ideal " + std::to_string(n), false,
              false};
    case InvarianceColumnKind::kLimit: {
      if (!a.limit) return {"none", "place A outscores every place-B image at every step", false, false};
      if (*a.limit >= n) return missing_cell("limit beyond the axis's steps");
      const auto& p = a.points[*a.limit];
      std::string title = "step " + std::to_string(*a.limit + 1) + " of " + std::to_string(n);
      if (!p.label.empty()) title.append(" (").append(p.label).append(")");
      title.append(": same ").append(fixed_text(p.same, 3)).append(", margin ").append(fixed_text(p.margin, 3));
      return {step_text(p.value, a.unit), title, false, false};
    }
    case InvarianceColumnKind::kMissingImages:
      return {std::to_string(a.missing_images), "same- and different-place images of this axis not found (scored 0)",
              false, false};
    case InvarianceColumnKind::kShoelace:
      if (!a.shoelace) return missing_cell("not recorded");
      if (!std::isfinite(*a.shoelace)) return missing_cell("not a finite number");
      return {fixed_text(*a.shoelace, 2), "the original's shoelace value (see the note below the table)", false, false};
  }
  return missing_cell("unknown column");
}

// The key a column is ranked by, higher is better; empty = not ranked (or no value).
std::optional<double> rank_key(const InvarianceAxisResult& a, InvarianceColumnKind kind) {
  switch (kind) {
    case InvarianceColumnKind::kAreaBetween:
      if (std::isfinite(a.area_between)) return a.area_between;
      return std::nullopt;
    case InvarianceColumnKind::kLimit:
      if (!a.limit) return std::numeric_limits<double>::infinity();
      return static_cast<double>(*a.limit);
    default:
      return std::nullopt;
  }
}

std::string column_key(InvarianceColumnKind kind) {
  switch (kind) {
    case InvarianceColumnKind::kAreaBetween:
      return "abc";
    case InvarianceColumnKind::kLimit:
      return "limit";
    case InvarianceColumnKind::kMissingImages:
      return "missing";
    case InvarianceColumnKind::kShoelace:
      return "shoelace";
  }
  return "unknown";
}

std::string column_head(InvarianceColumnKind kind) {
  switch (kind) {
    case InvarianceColumnKind::kAreaBetween:
      return "<th scope=\"col\" title=\"Area between the curves: the sum over the steps of the same-place score "
             "minus the different-place score; ideal n (the number of steps).\">ABC / n<br><span class=\"sub\">"
             "<span class=\"dir\">↑</span> ideal n</span></th>";
    case InvarianceColumnKind::kLimit:
      return "<th scope=\"col\" title=\"The first step at which the same-place score is at or below some "
             "different-place score of the axis; none = never.\">Limit<br><span class=\"sub\"><span "
             "class=\"dir\">↑</span> first failing step</span></th>";
    case InvarianceColumnKind::kMissingImages:
      return "<th scope=\"col\" title=\"Images of this axis not found on disk; they score 0.\">Missing<br><span "
             "class=\"sub\">images</span></th>";
    case InvarianceColumnKind::kShoelace:
      return "<th scope=\"col\" title=\"The original VPR-Bench's value for the area between the curves; see the "
             "note below the table.\">Original's value<sup>*</sup><br><span class=\"sub\">shoelace area</span></th>";
  }
  return "<th></th>";
}

}  // namespace

InvarianceLeaderboard build_invariance_leaderboard(const results::InvarianceDocument& document,
                                                   const std::string& set) {
  InvarianceLeaderboard board;
  bool found = false;
  for (const auto& s : document.sets)
    if (s.name == set) {
      board.set = s;
      found = true;
    }
  if (!found) throw Error("invariance leaderboard: no variation set \"" + set + "\" in the document");
  board.protocol = document.protocol;
  board.shoelace = document.protocol == "vprbench";
  board.techniques = document.techniques();
  for (const auto& axis : invariance_axes(document, set)) {
    std::vector<InvarianceColumnKind> kinds{InvarianceColumnKind::kAreaBetween, InvarianceColumnKind::kLimit,
                                            InvarianceColumnKind::kMissingImages};
    if (board.shoelace) kinds.push_back(InvarianceColumnKind::kShoelace);
    for (const auto kind : kinds) board.columns.push_back({axis.name, axis.unit, axis.steps, kind});
  }
  std::vector<std::vector<std::optional<double>>> keys;
  for (const auto& technique : board.techniques) {
    const results::InvarianceRun* run = document.find(set, technique);
    std::vector<InvarianceCell> row;
    std::vector<std::optional<double>> row_keys;
    for (const auto& column : board.columns) {
      const InvarianceAxisResult* a = run ? run->find_axis(column.axis) : nullptr;
      if (!run)
        row.push_back(missing_cell("not run on this set"));
      else if (!a)
        row.push_back(missing_cell("axis not in this run"));
      else
        row.push_back(cell_of(*a, column.kind));
      row_keys.push_back(a && !row.back().missing ? rank_key(*a, column.kind) : std::nullopt);
    }
    board.cells.push_back(std::move(row));
    keys.push_back(std::move(row_keys));
  }
  // Best per column; exact ties are all best.
  for (std::size_t c = 0; c < board.columns.size(); ++c) {
    std::optional<double> best;
    for (const auto& row : keys)
      if (row[c] && (!best || *row[c] > *best)) best = row[c];
    if (!best) continue;
    for (std::size_t t = 0; t < keys.size(); ++t) board.cells[t][c].best = keys[t][c] && *keys[t][c] == *best;
  }
  return board;
}

std::string invariance_leaderboard_html(const InvarianceLeaderboard& board, const std::string& id) {
  const results::VariationSetFacts& s = board.set;
  std::string h = "<div class=\"tablebox\">\n<table class=\"leaderboard invariance\" id=\"" + html_escape(id) +
                  "\">\n<caption>Area between the curves and limit, per axis <span class=\"note\">" +
                  html_escape(s.name) + ": " + std::to_string(s.images) + " images, " +
                  std::to_string(s.missing_images) + " missing; layout " + html_escape(s.layout) + "; keyframe " +
                  html_escape(s.keyframe) + "</span></caption>\n<thead>\n";
  // Row 1: one head per axis over its columns.
  h += "<tr><th scope=\"col\" rowspan=\"2\">Technique</th>";
  for (std::size_t c = 0; c < board.columns.size();) {
    std::size_t span = 0;
    while (c + span < board.columns.size() && board.columns[c + span].axis == board.columns[c].axis) ++span;
    const InvarianceColumn& col = board.columns[c];
    h += "<th scope=\"colgroup\" colspan=\"" + std::to_string(span) + "\" class=\"axis\">" +
         html_escape(axis_with_unit(col.axis, col.unit)) + " <span class=\"sub\">" + std::to_string(col.steps) +
         " steps</span></th>";
    c += span;
  }
  h += "</tr>\n<tr>";
  for (const auto& col : board.columns) h += column_head(col.kind);
  h += "</tr>\n</thead>\n<tbody>\n";
  const std::string set_attr = " data-set=\"" + html_escape(s.name) + "\"";
  for (std::size_t t = 0; t < board.techniques.size(); ++t) {
    const std::string technique = html_escape(board.techniques[t]);
    h += "<tr><th scope=\"row\">" + technique + "</th>";
    for (std::size_t c = 0; c < board.columns.size(); ++c) {
      const InvarianceCell& cell = board.cells[t][c];
      const std::string attrs = set_attr + " data-technique=\"" + technique + "\" data-axis=\"" +
                                html_escape(board.columns[c].axis) + "\" data-column=\"" +
                                column_key(board.columns[c].kind) + "\" title=\"" + html_escape(cell.title) + "\"";
      if (cell.missing)
        h += "<td class=\"missing\"" + attrs + ">—</td>";
      else if (cell.best)
        h += "<td class=\"best\"" + attrs + "><b>" + html_escape(cell.text) + "</b></td>";
      else
        h += "<td" + attrs + ">" + html_escape(cell.text) + "</td>";
    }
    h += "</tr>\n";
  }
  h += "</tbody>\n</table>\n</div>\n";
  if (board.shoelace)
    h += "<p class=\"footnote\"><sup>*</sup> The original's value, for comparison with its published numbers only: "
         "VPR-Bench computes its “area between the curves” as the unsigned shoelace area of one polygon through the "
         "same-place points followed by the different-place points in the same direction, not reversed. That "
         "polygon crosses itself, so its area is not the area between the curves: two flat curves at 1 and 0 give "
         "0, not n. ABC / n is the corrected value.</p>\n";
  return h;
}

}  // namespace vprbench::report
