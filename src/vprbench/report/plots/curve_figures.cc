#include "vprbench/report/plots/curve_figures.h"

#include <algorithm>
#include <cstdio>

#include "vprbench/report/plots/palette.h"

namespace vprbench::report::plots {

namespace {

int colour_of(const ReportData& data, const std::string& technique) {
  const auto all = data.techniques();
  return static_cast<int>(std::find(all.begin(), all.end(), technique) - all.begin());
}

std::string title_for(const RunData& any, const std::string& what) {
  return any.dataset + ": " + what + " (protocol " + any.protocol + ")";
}

}  // namespace

std::string format_score(const MaybeValue& v) {
  if (!v.value) return "—";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", *v.value);
  return buf;
}

Figure pr_figure(const ReportData& data, const std::string& dataset) {
  const auto runs = data.runs_of(dataset);
  Figure fig;
  fig.title = title_for(*runs.front(), "precision-recall curves");
  Panel panel;
  panel.x = {"Recall", 0.0, 1.0, false};
  panel.y = {"Precision", 0.0, 1.02, false};
  for (const RunData* run : runs)
    panel.series.push_back({run->technique + "  AUC-PR " + format_score(run->metric("auc_pr")), run->pr.x, run->pr.y,
                            colour_of(data, run->technique)});
  fig.panels.push_back(std::move(panel));
  return fig;
}

Figure recall_at_n_figure(const ReportData& data, const std::string& dataset) {
  const auto runs = data.runs_of(dataset);
  Figure fig;
  fig.title = title_for(*runs.front(), "RecallRate@N");
  Panel panel;
  panel.x = {"N (number of top-ranked references considered)", 0.5, std::nullopt, false};
  panel.y = {"RecallRate@N (fraction of queries)", 0.0, 1.02, false};
  double max_n = 1;
  for (const RunData* run : runs) {
    Series s{run->technique, {}, {}, colour_of(data, run->technique)};
    s.markers = true;
    for (const auto& [n, v] : run->recall_at_n) {
      if (!v.value) continue;
      s.x.push_back(n);
      s.y.push_back(*v.value);
      max_n = std::max(max_n, static_cast<double>(n));
    }
    const auto r1 = run->recall_at_n.find(1);
    if (r1 != run->recall_at_n.end()) s.label += "  R@1 " + format_score(r1->second);
    panel.series.push_back(std::move(s));
  }
  panel.x.max = max_n + 0.5;
  fig.panels.push_back(std::move(panel));
  return fig;
}

std::optional<Figure> roc_figure(const ReportData& data, const std::string& dataset) {
  const auto runs = data.runs_of(dataset);
  if (std::none_of(runs.begin(), runs.end(), [](const RunData* r) { return r->roc.has_value(); })) return std::nullopt;
  Figure fig;
  fig.title = title_for(*runs.front(), "ROC curves");
  Panel panel;
  panel.x = {"False positive rate", 0.0, 1.0, false};
  panel.y = {"True positive rate", 0.0, 1.02, false};
  for (const RunData* run : runs) {
    if (!run->roc) continue;
    panel.series.push_back({run->technique + "  AUC-ROC " + format_score(run->metric("auc_roc")), run->roc->x,
                            run->roc->y, colour_of(data, run->technique)});
  }
  Series chance{"chance", {0, 1}, {0, 1}, kGrey, LineStyle::kDashed};
  panel.series.push_back(std::move(chance));
  fig.panels.push_back(std::move(panel));
  return fig;
}

std::optional<Figure> tp_gap_figure(const ReportData& data, const std::string& dataset) {
  const auto runs = data.runs_of(dataset);
  if (std::all_of(runs.begin(), runs.end(), [](const RunData* r) { return r->tp_gap_histogram.empty(); }))
    return std::nullopt;
  Figure fig;
  fig.title = title_for(*runs.front(), "true-positive trajectory distribution");
  Panel panel;
  // Most gaps are 1-3 frames, with a long tail of single counts: a log count axis keeps both visible.
  panel.x = {"Distance between consecutive true positives (frames; 1 frame = 1 m assumed)", 0.0, std::nullopt, false};
  panel.y = {"Number of true positives (log scale)", 0.8, std::nullopt, true};
  for (const RunData* run : runs) {
    Series s{run->technique, {}, {}, colour_of(data, run->technique)};
    s.markers = true;
    for (const auto& [gap, count] : run->tp_gap_histogram) {
      s.x.push_back(gap);
      s.y.push_back(count);
    }
    panel.series.push_back(std::move(s));
  }
  fig.panels.push_back(std::move(panel));
  return fig;
}

}  // namespace vprbench::report::plots
