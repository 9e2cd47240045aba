#include "vprbench/report/sweep_section.h"

#include <algorithm>
#include <cmath>

#include "vprbench/core/number_text.h"
#include "vprbench/report/html_text.h"
#include "vprbench/report/plots/chart.h"
#include "vprbench/report/provenance_table.h"
#include "vprbench/report/value_text.h"
#include "vprbench/results/sweep_json.h"

namespace vprbench::report {

namespace {

using results::SweepDocument;

std::string param_sweep_cell_score(const std::optional<double>& v) { return v ? fixed_text(*v, 3) : std::string("—"); }
std::string param_sweep_cell_ms(const std::optional<double>& s) {
  return s ? value_text(*s, results::Unit::kSeconds) : std::string("—");
}

plots::Figure param_sweep_figure(const SweepDocument& d) {
  plots::Figure fig;
  fig.title = d.technique + ": " + d.parameter_label() + " swept on " + d.dataset + " (protocol " + d.protocol + ")";
  plots::Panel panel;
  panel.x = {"Descriptor size (bytes per image, log scale)", std::nullopt, std::nullopt, true};
  panel.y = {"Accuracy", 0.0, 1.0, false};
  panel.y2 = plots::Axis{"t_m (ms per query-reference pair)", 0.0, std::nullopt, false};
  // One series per metric of the sweep (solid, dashed, ...), then t_m on the right axis.
  std::vector<plots::Series> series;
  const plots::LineStyle styles[] = {plots::LineStyle::kSolid, plots::LineStyle::kDashed};
  for (std::size_t m = 0; m < d.metrics.size(); ++m)
    series.push_back({results::column_of(d.metrics[m]).label, {}, {}, static_cast<int>(m), styles[m % 2]});
  series.push_back({"t_m (right axis)", {}, {}, static_cast<int>(d.metrics.size()), plots::LineStyle::kDotted});
  for (auto& s : series) s.markers = true;
  series.back().secondary = true;
  for (const auto& p : d.points) {
    const double bytes = p.bytes ? static_cast<double>(*p.bytes) : std::nan("");
    for (std::size_t m = 0; m < d.metrics.size(); ++m) {
      series[m].x.push_back(bytes);
      series[m].y.push_back(m < p.metrics.size() ? p.metrics[m].value_or(std::nan("")) : std::nan(""));
    }
    if (!series.empty()) series.front().point_labels.push_back(d.parameter() + "=" + p.values.front());
    series.back().x.push_back(bytes);
    series.back().y.push_back(p.match_s ? *p.match_s * 1e3 : std::nan(""));
  }
  // A line joins the points in size order, so that it reads left to right.
  for (auto& each : series) {
    plots::Series* s = &each;
    std::vector<std::size_t> order(s->x.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s->x[a] < s->x[b]; });
    plots::Series sorted = *s;
    for (std::size_t i = 0; i < order.size(); ++i) {
      sorted.x[i] = s->x[order[i]];
      sorted.y[i] = s->y[order[i]];
      if (!s->point_labels.empty()) sorted.point_labels[i] = s->point_labels[order[i]];
    }
    *s = std::move(sorted);
  }
  panel.series = std::move(series);
  fig.panels.push_back(std::move(panel));
  return fig;
}

std::string param_sweep_table_html(const SweepDocument& d) {
  std::string h = "<div class=\"tablebox\">\n<table class=\"info\"><caption>Sweep of " +
                  html_escape(d.parameter_label()) + " of " + html_escape(d.technique) + "</caption>\n<thead><tr><th>" +
                  html_escape(d.parameter_label()) + "</th><th>Run</th>";
  for (const auto& m : d.metrics) h += "<th>" + html_escape(results::short_label(m)) + "</th>";
  h += "<th>Bytes</th><th>Dims</th><th>Dtype</th><th>t_e (ms)</th><th>t_m (ms)</th></tr></thead>\n<tbody>\n";
  for (const auto& p : d.points) {
    h += "<tr><th>" + html_escape(SweepDocument::value_label(p)) + "</th><td class=\"mono\" title=\"" +
         html_escape(p.spec) + "\">" + html_escape(p.run) + "</td>";
    for (std::size_t m = 0; m < d.metrics.size(); ++m)
      h += "<td>" + param_sweep_cell_score(m < p.metrics.size() ? p.metrics[m] : std::nullopt) + "</td>";
    h += "<td>" + (p.bytes ? std::to_string(*p.bytes) : "—") + "</td><td>" + (p.dims ? std::to_string(*p.dims) : "—") +
         "</td><td>" + html_escape(p.dtype.empty() ? "—" : p.dtype) + "</td><td>" +
         html_escape(param_sweep_cell_ms(p.encode_s)) + "</td><td>" + html_escape(param_sweep_cell_ms(p.match_s)) +
         "</td></tr>\n";
  }
  return h + "</tbody></table></div>\n";
}

}  // namespace

PageSection build_sweep_section(const SweepDocument& d, const std::filesystem::path& outdir) {
  PageSection out;
  out.meta_html = "Parameter sweep: " + html_escape(d.parameter_label()) + " of <b>" + html_escape(d.technique) +
                  "</b> on " + html_escape(d.dataset) + ", " + std::to_string(d.points.size()) + " value(s), created " +
                  html_escape(d.created_utc);
  out.nav_html = "<a href=\"#sweep\">Sweep</a>";
  const auto stem = outdir / "figures" / "sweep_accuracy_bytes";
  plots::render_figure(param_sweep_figure(d), stem);
  const std::filesystem::path png = stem.string() + ".png", svg = stem.string() + ".svg";
  out.figures = {png, svg};
  std::string& h = out.body_html;
  h = "<h2 id=\"sweep\">Parameter sweep: " + html_escape(d.parameter_label()) + " of " + html_escape(d.technique) +
      "</h2>\n";
  h += "<p>Each value of " + html_escape(d.parameter_label()) +
       " is one run of the evaluation above (named in the Run column); the figures below are read from "
       "results.json, as its leaderboard gives them. Descriptor size is one image's descriptor; t_e is the "
       "encoding time of one query image and t_m the matching time of one query-reference pair.</p>\n";
  h += inline_png_figure_html(png, "Accuracy and t_m against descriptor size",
                              "AUC-PR (solid) and RecallRate@1 (dashed) on the left axis, t_m (dotted) on the right "
                              "axis, against descriptor bytes on a log scale; each point is labelled with its value. "
                              "(SVG: figures/" +
                                  html_escape(svg.filename().string()) + ")");
  h += param_sweep_table_html(d);
  out.provenance_html =
      provenance_table_html({"sweep.json", d.vprbench_version, d.created_utc, d.protocol, d.command, d.machine});
  return out;
}

PageSection sweep_section(const std::filesystem::path& outdir) {
  return build_sweep_section(results::read_sweep_json(outdir / "sweep.json"), outdir);
}

}  // namespace vprbench::report
