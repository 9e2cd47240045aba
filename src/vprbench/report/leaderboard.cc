#include "vprbench/report/leaderboard.h"

#include <cstdio>

#include "vprbench/report/html_text.h"

namespace vprbench::report {

namespace {

std::string score_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

// Seconds shown as milliseconds with three significant digits (whole milliseconds from 100 up).
std::string ms_text(double seconds) {
  const double ms = seconds * 1e3;
  char buf[32];
  std::snprintf(buf, sizeof buf, ms >= 100 ? "%.0f" : "%#.3g", ms);
  return buf;
}

std::string bytes_text(double bytes) {
  char buf[32];
  if (bytes < 1024)
    std::snprintf(buf, sizeof buf, "%.0f B", bytes);
  else if (bytes < 1024.0 * 1024)
    std::snprintf(buf, sizeof buf, "%.1f KiB", bytes / 1024);
  else
    std::snprintf(buf, sizeof buf, "%.2f MiB", bytes / (1024.0 * 1024));
  return buf;
}

LeaderboardMetric score_metric(std::string key, std::string title, std::string description) {
  return {key, std::move(title), std::move(description), Better::kHigher,
          [key](const RunData& r) { return r.metric(key); }, score_text};
}

LeaderboardMetric recall_metric(int n) {
  return {"recall_at_" + std::to_string(n), "RecallRate@" + std::to_string(n),
          "Fraction of queries with a correct reference among the " + std::to_string(n) + " best-scoring references.",
          Better::kHigher,
          [n](const RunData& r) -> MaybeValue {
            const auto it = r.recall_at_n.find(n);
            if (it == r.recall_at_n.end()) return {std::nullopt, "N = " + std::to_string(n) + " not computed"};
            return it->second;
          },
          score_text};
}

}  // namespace

const std::vector<LeaderboardMetric>& leaderboard_metrics() {
  static const std::vector<LeaderboardMetric> metrics = [] {
    std::vector<LeaderboardMetric> m;
    m.push_back(score_metric("auc_pr", "AUC-PR", "Area under the precision-recall curve (higher is better)."));
    m.push_back(recall_metric(1));
    m.push_back(recall_metric(5));
    m.push_back(recall_metric(10));
    m.push_back(score_metric("extended_precision", "Extended precision (EP)",
                             "(P@R0 + R@100P) / 2, Ferrarini et al. 2020 (higher is better)."));
    m.push_back(score_metric("auc_roc", "AUC-ROC", "Area under the ROC curve (higher is better)."));
    m.push_back({"encode_s", "t_e: encoding time (ms per query image)",
                 "Mean time to compute one query descriptor (lower is better).", Better::kLower,
                 [](const RunData& r) { return r.encode_s; }, ms_text});
    m.push_back({"match_s", "t_m: matching time (ms per query-reference pair)",
                 "Mean time to match one query against one reference (lower is better).", Better::kLower,
                 [](const RunData& r) { return r.match_s; }, ms_text});
    m.push_back({"descriptor_bytes", "Descriptor size (per image)", "Memory of one image's descriptor (lower is better).",
                 Better::kLower, [](const RunData& r) { return r.descriptor_bytes; }, bytes_text});
    return m;
  }();
  return metrics;
}

Leaderboard build_leaderboard(const ReportData& data, const LeaderboardMetric& metric) {
  Leaderboard board;
  board.metric = &metric;
  board.datasets = data.datasets();
  board.techniques = data.techniques();
  for (const auto& dataset : board.datasets) {
    std::vector<LeaderboardCell> row;
    for (const auto& technique : board.techniques) {
      const RunData* run = data.find(dataset, technique);
      row.push_back({run ? metric.value(*run) : MaybeValue{std::nullopt, "not run on this dataset"}, false});
    }
    // The best of the row; exact ties (equal doubles) are all best.
    const LeaderboardCell* best = nullptr;
    for (const auto& cell : row) {
      if (!cell.value.value) continue;
      if (!best || (metric.better == Better::kHigher ? *cell.value.value > *best->value.value
                                                     : *cell.value.value < *best->value.value))
        best = &cell;
    }
    if (best) {
      const double target = *best->value.value;
      for (auto& cell : row) cell.best = cell.value.value && *cell.value.value == target;
    }
    board.cells.push_back(std::move(row));
  }
  return board;
}

std::string leaderboard_html(const Leaderboard& board) {
  const LeaderboardMetric& m = *board.metric;
  std::string h = "<table class=\"leaderboard\" id=\"lb-" + html_escape(m.id) + "\">\n<caption>" + html_escape(m.title) +
                  " <span class=\"note\">" + html_escape(m.description) + "</span></caption>\n<thead><tr><th>Dataset</th>";
  for (const auto& t : board.techniques) h += "<th>" + html_escape(t) + "</th>";
  h += "</tr></thead>\n<tbody>\n";
  for (std::size_t d = 0; d < board.datasets.size(); ++d) {
    h += "<tr><th>" + html_escape(board.datasets[d]) + "</th>";
    for (std::size_t t = 0; t < board.techniques.size(); ++t) {
      const LeaderboardCell& cell = board.cells[d][t];
      std::string attrs = " data-dataset=\"" + html_escape(board.datasets[d]) + "\" data-technique=\"" +
                          html_escape(board.techniques[t]) + "\" data-metric=\"" + html_escape(m.id) + "\"";
      if (!cell.value.value) {
        h += "<td class=\"missing\"" + attrs + " title=\"" + html_escape(cell.value.reason) + "\">—</td>";
        continue;
      }
      const std::string text = html_escape(m.format(*cell.value.value));
      if (cell.best)
        h += "<td class=\"best\"" + attrs + "><b>" + text + "</b></td>";
      else
        h += "<td" + attrs + ">" + text + "</td>";
    }
    h += "</tr>\n";
  }
  h += "</tbody>\n</table>\n";
  return h;
}

}  // namespace vprbench::report
