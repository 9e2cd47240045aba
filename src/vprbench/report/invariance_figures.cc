#include "vprbench/report/invariance_figures.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "vprbench/core/file_names.h"
#include "vprbench/core/number_text.h"
#include "vprbench/report/plots/palette.h"

namespace vprbench::report {

namespace {

using plots::LineStyle;
using plots::Series;
using results::InvarianceAxisResult;
using results::InvarianceDocument;

// Glyphs (DejaVu Sans has both) drawn larger than the text, so a single point stands out from the lines.
constexpr const char* kLimitGlyph = "\u25c6";    // black diamond
constexpr const char* kMissingGlyph = "\u00d7";  // multiplication sign
constexpr double kLimitScale = 1.7, kMissingScale = 1.4;

// The step indices in order of their values: layout.json allows unsorted values, and a curve is drawn left to
// right (the limit and the ABC keep step order).
std::vector<std::size_t> by_value(const InvarianceAxisResult& a) {
  std::vector<std::size_t> order(a.points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return a.points[i].value < a.points[j].value; });
  return order;
}

// A legend-only entry: no points, so nothing is drawn in the panel.
Series legend_entry(const std::string& label, LineStyle style, bool line, const char* glyph = nullptr,
                    double scale = 1) {
  Series s{label, {}, {}, plots::kBlack, style};
  s.line = line;
  if (glyph) {
    s.markers = true;
    s.marker = glyph;
    s.marker_scale = scale;
  }
  return s;
}

}  // namespace

std::vector<InvarianceAxisKey> invariance_axes(const InvarianceDocument& document, const std::string& set) {
  std::vector<InvarianceAxisKey> keys;
  for (const auto& run : document.runs) {
    if (run.set != set) continue;
    for (const auto& a : run.axes)
      if (std::none_of(keys.begin(), keys.end(), [&](const InvarianceAxisKey& k) { return k.name == a.axis; }))
        keys.push_back({a.axis, a.unit, a.points.size()});
  }
  return keys;
}

std::string axis_with_unit(const std::string& axis, const std::string& unit) {
  if (unit.empty()) return axis;
  std::string s = axis;
  s.append(" (").append(unit).append(")");
  return s;
}

plots::Figure invariance_figure(const InvarianceDocument& document, const std::string& set, const std::string& axis) {
  const auto techniques = document.techniques();
  plots::Figure fig;
  std::string unit;
  for (const auto& k : invariance_axes(document, set))
    if (k.name == axis) unit = k.unit;
  fig.title = set + ": " + axis + " (protocol " + document.protocol + ")";
  plots::Panel panel;
  panel.x = {axis_with_unit(axis, unit), std::nullopt, std::nullopt, false};
  panel.y = {"Score, keyframe = 1", std::nullopt, std::nullopt, false};
  double lo = 0, hi = 1.05;
  std::vector<Series> limits, missing;
  bool any_limit = false, any_missing = false;
  for (std::size_t t = 0; t < techniques.size(); ++t) {
    const results::InvarianceRun* run = document.find(set, techniques[t]);
    const InvarianceAxisResult* a = run ? run->find_axis(axis) : nullptr;
    if (!a || a->points.empty()) continue;
    const int colour = static_cast<int>(t);
    Series same{techniques[t] + "  ABC " + fixed_text(a->area_between, 2) + " / " + std::to_string(a->points.size()),
                {},
                {},
                colour,
                LineStyle::kSolid};
    Series different{"", {}, {}, colour, LineStyle::kDashed};
    Series gaps{"", {}, {}, plots::kBlack};
    gaps.line = false;
    gaps.markers = true;
    gaps.marker = kMissingGlyph;
    gaps.marker_scale = kMissingScale;
    for (const std::size_t i : by_value(*a)) {
      const auto& p = a->points[i];
      same.x.push_back(p.value);
      same.y.push_back(p.same);
      different.x.push_back(p.value);
      different.y.push_back(p.different);
      for (const double y : {p.same, p.different}) {
        if (!std::isfinite(y)) continue;
        lo = std::min(lo, y);
        hi = std::max(hi, y * 1.03);
      }
      for (const auto& [is_missing, y] :
           {std::pair{p.same_missing, p.same}, std::pair{p.different_missing, p.different}}) {
        if (!is_missing) continue;
        gaps.x.push_back(p.value);
        gaps.y.push_back(y);
      }
    }
    panel.series.push_back(std::move(same));
    panel.series.push_back(std::move(different));
    if (a->limit && *a->limit < a->points.size()) {
      Series mark{"", {a->points[*a->limit].value}, {a->points[*a->limit].same}, colour};
      mark.line = false;
      mark.markers = true;
      mark.marker = kLimitGlyph;
      mark.marker_scale = kLimitScale;
      limits.push_back(std::move(mark));
      any_limit = true;
    }
    if (!gaps.x.empty()) {
      missing.push_back(std::move(gaps));
      any_missing = true;
    }
  }
  // A little room below 0, so a curve at 0 (a missing image) is not hidden by the frame.
  panel.y.min = lo - 0.03 * (hi - lo);
  panel.y.max = hi;
  // Marks drawn last, above every line; a missing image's × above a limit's ◆ (a missing image often is the
  // limit, under the vprbench protocol).
  for (auto& s : limits) panel.series.push_back(std::move(s));
  for (auto& s : missing) panel.series.push_back(std::move(s));
  panel.series.push_back(legend_entry("same place (A vs A varied)", LineStyle::kSolid, true));
  panel.series.push_back(legend_entry("different place (A vs B)", LineStyle::kDashed, true));
  if (any_limit)
    panel.series.push_back(
        legend_entry("limit (A no longer wins)", LineStyle::kSolid, false, kLimitGlyph, kLimitScale));
  if (any_missing)
    panel.series.push_back(
        legend_entry("missing image (scores 0)", LineStyle::kSolid, false, kMissingGlyph, kMissingScale));
  fig.panels.push_back(std::move(panel));
  return fig;
}

std::vector<InvarianceFigureFile> write_invariance_figures(const InvarianceDocument& document,
                                                           const std::filesystem::path& figures) {
  std::vector<InvarianceFigureFile> files;
  UniqueFileNames names;
  for (const auto& set : document.sets) {
    for (const auto& axis : invariance_axes(document, set.name)) {
      std::string stem = "invariance_";
      stem.append(file_safe_name(set.name)).append("_").append(file_safe_name(axis.name));
      const plots::Figure fig = invariance_figure(document, set.name, axis.name);
      const std::filesystem::path path = figures / names.claim(stem);
      plots::render_figure(fig, path);
      files.push_back({set.name, axis.name, fig.title, path.string() + ".png", path.string() + ".svg"});
    }
  }
  return files;
}

}  // namespace vprbench::report
