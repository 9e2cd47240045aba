#include "vprbench/report/leaderboard.h"

#include "vprbench/report/html_text.h"
#include "vprbench/report/value_text.h"

namespace vprbench::report {

Leaderboard build_leaderboard(const results::ResultsDocument& data, const results::MetricColumn& metric) {
  Leaderboard board;
  board.metric = &metric;
  board.datasets = data.datasets();
  board.techniques = data.techniques();
  for (const auto& dataset : board.datasets) {
    std::vector<LeaderboardCell> row;
    for (const auto& technique : board.techniques) {
      const results::RunRecord* run = data.find(dataset, technique);
      row.push_back({run ? metric.get(*run) : MetricValue::undefined("not run on this dataset"), false});
    }
    // The best of the row; exact ties (equal doubles) are all best.
    const LeaderboardCell* best = nullptr;
    for (const auto& cell : row) {
      if (!cell.value.value) continue;
      if (!best || (metric.direction == results::Direction::kHigherIsBetter ? *cell.value.value > *best->value.value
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
  const results::MetricColumn& m = *board.metric;
  std::string h = "<table class=\"leaderboard\" id=\"lb-" + html_escape(m.key) + "\">\n<caption>" +
                  html_escape(m.label) + " <span class=\"note\">" + html_escape(m.description) +
                  "</span></caption>\n<thead><tr><th>Dataset</th>";
  for (const auto& t : board.techniques) h += "<th>" + html_escape(t) + "</th>";
  h += "</tr></thead>\n<tbody>\n";
  for (std::size_t d = 0; d < board.datasets.size(); ++d) {
    h += "<tr><th>" + html_escape(board.datasets[d]) + "</th>";
    for (std::size_t t = 0; t < board.techniques.size(); ++t) {
      const LeaderboardCell& cell = board.cells[d][t];
      std::string attrs = " data-dataset=\"" + html_escape(board.datasets[d]) + "\" data-technique=\"" +
                          html_escape(board.techniques[t]) + "\" data-metric=\"" + html_escape(m.key) + "\"";
      if (!cell.value.value) {
        h += "<td class=\"missing\"" + attrs + " title=\"" + html_escape(cell.value.undefined_reason) + "\">—</td>";
        continue;
      }
      const std::string text = html_escape(value_text(*cell.value.value, m.unit));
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
