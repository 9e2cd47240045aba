#include "vprbench/report/plots/curve_figures.h"

#include <algorithm>

#include "vprbench/report/plots/palette.h"
#include "vprbench/report/value_text.h"

namespace vprbench::report::plots {

namespace {

using results::MetricColumn;
using results::MetricId;
using results::ResultsDocument;
using results::RunRecord;

// The value of a table metric for a series label: "0.954", or "—" when undefined.
std::string score_label(const RunRecord& run, MetricId id) {
  const MetricColumn& column = results::metric_column(id);
  return column.label + " " + value_text(column.get(run), column.unit);
}

int colour_of(const ResultsDocument& data, const std::string& technique) {
  const auto all = data.techniques();
  return static_cast<int>(std::find(all.begin(), all.end(), technique) - all.begin());
}

std::string title_for(const RunRecord& any, const std::string& what) {
  return any.dataset.name + ": " + what + " (protocol " + any.protocol + ")";
}

}  // namespace

Figure pr_figure(const ResultsDocument& data, const std::string& dataset) {
  const auto runs = data.runs_of(dataset);
  Figure fig;
  fig.title = title_for(*runs.front(), "precision-recall curves");
  Panel panel;
  panel.x = {"Recall", 0.0, 1.0, false};
  panel.y = {"Precision", 0.0, 1.02, false};
  for (const RunRecord* run : runs)
    panel.series.push_back({run->technique.name + "  " + score_label(*run, MetricId::kAucPr), run->metrics.pr.x,
                            run->metrics.pr.y, colour_of(data, run->technique.name)});
  fig.panels.push_back(std::move(panel));
  return fig;
}

Figure recall_at_n_figure(const ResultsDocument& data, const std::string& dataset) {
  const auto runs = data.runs_of(dataset);
  Figure fig;
  fig.title = title_for(*runs.front(), "RecallRate@N");
  Panel panel;
  panel.x = {"N (number of top-ranked references considered)", 0.5, std::nullopt, false};
  panel.y = {"RecallRate@N (fraction of queries)", 0.0, 1.02, false};
  double max_n = 1;
  for (const RunRecord* run : runs) {
    Series s{run->technique.name, {}, {}, colour_of(data, run->technique.name)};
    s.markers = true;
    for (const auto& [n, v] : run->metrics.recall_at_n) {
      if (!v.value) continue;
      s.x.push_back(n);
      s.y.push_back(*v.value);
      max_n = std::max(max_n, static_cast<double>(n));
    }
    if (run->metrics.recall_at_n.count(1))
      s.label += "  R@1 " + value_text(run->metrics.recall_at_n.at(1), results::Unit::kScore);
    panel.series.push_back(std::move(s));
  }
  panel.x.max = max_n + 0.5;
  fig.panels.push_back(std::move(panel));
  return fig;
}

std::optional<Figure> roc_figure(const ResultsDocument& data, const std::string& dataset) {
  const auto runs = data.runs_of(dataset);
  if (std::none_of(runs.begin(), runs.end(), [](const RunRecord* r) { return !r->metrics.roc.x.empty(); }))
    return std::nullopt;
  Figure fig;
  fig.title = title_for(*runs.front(), "ROC curves");
  Panel panel;
  panel.x = {"False positive rate", 0.0, 1.0, false};
  panel.y = {"True positive rate", 0.0, 1.02, false};
  for (const RunRecord* run : runs) {
    if (run->metrics.roc.x.empty()) continue;
    panel.series.push_back({run->technique.name + "  " + score_label(*run, MetricId::kAucRoc), run->metrics.roc.x,
                            run->metrics.roc.y, colour_of(data, run->technique.name)});
  }
  Series chance{"chance", {0, 1}, {0, 1}, kGrey, LineStyle::kDashed};
  panel.series.push_back(std::move(chance));
  fig.panels.push_back(std::move(panel));
  return fig;
}

std::optional<Figure> tp_gap_figure(const ResultsDocument& data, const std::string& dataset) {
  const auto runs = data.runs_of(dataset);
  if (std::all_of(runs.begin(), runs.end(), [](const RunRecord* r) { return r->metrics.tp_gap_histogram.empty(); }))
    return std::nullopt;
  Figure fig;
  fig.title = title_for(*runs.front(), "true-positive trajectory distribution");
  Panel panel;
  // Most gaps are 1-3 frames, with a long tail of single counts: a log count axis keeps both visible.
  panel.x = {"Distance between consecutive true positives (frames; 1 frame = 1 m assumed)", 0.0, std::nullopt, false};
  panel.y = {"Number of true positives (log scale)", 0.8, std::nullopt, true};
  for (const RunRecord* run : runs) {
    Series s{run->technique.name, {}, {}, colour_of(data, run->technique.name)};
    s.markers = true;
    for (const auto& [gap, count] : run->metrics.tp_gap_histogram) {
      s.x.push_back(gap);
      s.y.push_back(count);
    }
    panel.series.push_back(std::move(s));
  }
  fig.panels.push_back(std::move(panel));
  return fig;
}

}  // namespace vprbench::report::plots
