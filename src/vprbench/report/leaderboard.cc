#include "vprbench/report/leaderboard.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vprbench/core/error.h"
#include "vprbench/report/html_text.h"
#include "vprbench/report/value_text.h"

namespace vprbench::report {

namespace {

bool better(results::Direction direction, double a, double b) {
  return direction == results::Direction::kHigherIsBetter ? a > b : a < b;
}

// Marks the best cells of column `m`; exact ties (equal doubles) are all best.
void mark_best(std::vector<std::vector<LeaderboardCell>>& cells, std::size_t m, results::Direction direction) {
  const MetricValue* best = nullptr;
  for (const auto& row : cells) {
    const MetricValue& v = row[m].value;
    if (v.value && (!best || better(direction, *v.value, *best->value))) best = &v;
  }
  if (!best) return;
  const double target = *best->value;
  for (auto& row : cells) row[m].best = row[m].value.value && *row[m].value.value == target;
}

// A single best value of column `m` against the runner-up, by the dataset's paired tests: significant when
// p < 0.05 against every technique holding the runner-up value. Ties and untested columns are left alone.
void test_best_against_runner_up(Leaderboard& board, std::size_t m, const results::DatasetStatistics& statistics) {
  std::size_t best_row = board.cells.size(), bests = 0;
  for (std::size_t t = 0; t < board.cells.size(); ++t)
    if (board.cells[t][m].best) best_row = t, ++bests;
  if (bests != 1) return;
  const results::Direction direction = board.metrics[m].direction;
  std::optional<double> runner_value;
  for (std::size_t t = 0; t < board.cells.size(); ++t) {
    const auto& v = board.cells[t][m].value.value;
    if (t != best_row && v && (!runner_value || better(direction, *v, *runner_value))) runner_value = *v;
  }
  if (!runner_value) return;
  LeaderboardCell& best = board.cells[best_row][m];
  for (std::size_t t = 0; t < board.cells.size(); ++t) {
    const auto& v = board.cells[t][m].value.value;
    if (t == best_row || !v || *v != *runner_value) continue;
    const auto test = statistics.find(board.techniques[best_row], board.techniques[t], board.metrics[m].key);
    if (!test) {  // a runner-up without a test: nothing can be said
      best.runner_up.clear();
      return;
    }
    if (best.runner_up.empty() || test->p_value > best.p_vs_runner_up) {
      best.runner_up = board.techniques[t];
      best.p_vs_runner_up = test->p_value;
      best.p_replicates = test->replicates;
    }
  }
  best.significant = !(best.p_vs_runner_up >= 0.05) && !std::isnan(best.p_vs_runner_up);
}

std::string interval_text(const results::MetricInterval& interval, results::Unit unit) {
  if (!std::isfinite(interval.lower) || !std::isfinite(interval.upper)) return {};
  return value_text(interval.lower, unit) + "–" + value_text(interval.upper, unit);
}

std::string p_text(double p, std::size_t replicates) {
  char buf[32];
  if (p == 0.0 && replicates > 0) {
    std::snprintf(buf, sizeof buf, "< %.3g", 2.0 / static_cast<double>(replicates));
    return buf;
  }
  std::snprintf(buf, sizeof buf, p < 0.001 ? "< 0.001" : "%.3f", p);
  return buf;
}

// The short name of a column head, escaped, in a span that the style sheet keeps on one line in a wide
// window. In a narrow one (800 px) it may break, at the chosen places only so nine columns still fit: never
// after the hyphen of "AUC-PR" (a lone "AUC-" line reads badly), but after the "@" of "RecallRate@10" (the
// widest head otherwise).
std::string head_name(const std::string& name) {
  std::string h;
  std::size_t begin = 0;
  while (begin <= name.size()) {
    const std::size_t end = std::min(name.find(' ', begin), name.size());
    std::string word = html_escape(name.substr(begin, end - begin));
    if (const auto at = word.find('@'); at != std::string::npos) word.insert(at + 1, "<wbr>");
    if (word.find('-') != std::string::npos) word = "<span class=\"nobr\">" + word + "</span>";
    h += (begin ? " " : "") + word;
    begin = end + 1;
  }
  return "<span class=\"name\">" + h + "</span>";
}

// A column head: the label's short name on the first line; below it, smaller, the direction arrow and the
// rest of the label ("encoding time (ms per query image)" after "t_e: ", "(EP)" after "Extended
// precision"). The description is its tooltip.
std::string column_head(const results::MetricColumn& m) {
  std::size_t cut = m.label.find(": "), skip = 2;
  if (cut == std::string::npos) {
    cut = m.label.find(" (");
    skip = 1;
  }
  const std::string arrow = m.direction == results::Direction::kHigherIsBetter ? "↑" : "↓";
  std::string h = "<th scope=\"col\" title=\"" + html_escape(m.description) + "\">" +
                  head_name(m.label.substr(0, cut)) + "<br><span class=\"sub\"><span class=\"dir\">" + arrow +
                  "</span>";
  if (cut != std::string::npos) h += ' ' + html_escape(m.label.substr(cut + skip));
  return h + "</span></th>";
}

std::string value_cell(const LeaderboardCell& cell, const std::string& attrs, results::Unit unit) {
  if (!cell.value.value)
    return "<td class=\"missing\"" + attrs + " title=\"" + html_escape(cell.value.undefined_reason) + "\">—</td>";
  const std::string text = html_escape(value_text(*cell.value.value, unit));
  std::string ci;
  if (cell.interval)
    if (const std::string range = interval_text(*cell.interval, unit); !range.empty())
      ci = "<br><span class=\"ci\">" + html_escape(range) + "</span>";
  if (cell.best && !cell.significant)
    return "<td class=\"best-ns\"" + attrs + " title=\"best, but not significantly better than " +
           html_escape(cell.runner_up) +
           " (paired bootstrap p = " + html_escape(p_text(cell.p_vs_runner_up, cell.p_replicates)) + ")\">" + text +
           ci + "</td>";
  if (cell.best) {
    const std::string title =
        cell.runner_up.empty()
            ? ""
            : " title=\"better than the runner-up " + html_escape(cell.runner_up) +
                  " (paired bootstrap p = " + html_escape(p_text(cell.p_vs_runner_up, cell.p_replicates)) + ")\"";
    return "<td class=\"best\"" + attrs + title + "><b>" + text + "</b>" + ci + "</td>";
  }
  return "<td" + attrs + ">" + text + ci + "</td>";
}

}  // namespace

Leaderboard build_leaderboard(const results::ResultsDocument& data, const std::string& dataset,
                              const std::vector<results::MetricColumn>& metrics) {
  const auto runs = data.runs_of(dataset);
  if (runs.empty()) throw Error("leaderboard: no run on dataset \"" + dataset + "\"");
  Leaderboard board;
  board.dataset = runs.front()->dataset;
  board.techniques = data.techniques();
  board.metrics = metrics;
  for (const auto& technique : board.techniques) {
    const results::RunRecord* run = data.find(dataset, technique);
    std::vector<LeaderboardCell> row;
    for (const auto& m : metrics) {
      LeaderboardCell cell;
      cell.value = run ? m.get(*run) : MetricValue::undefined("not run on this dataset");
      if (run)
        if (const auto it = run->intervals.find(m.key); it != run->intervals.end()) cell.interval = it->second;
      row.push_back(std::move(cell));
    }
    board.cells.push_back(std::move(row));
  }
  const results::DatasetStatistics* statistics = data.statistics ? data.statistics->find(dataset) : nullptr;
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    mark_best(board.cells, m, metrics[m].direction);
    if (statistics) test_best_against_runner_up(board, m, *statistics);
  }
  return board;
}

std::string leaderboard_html(const Leaderboard& board, const std::string& id) {
  const results::DatasetFacts& d = board.dataset;
  std::string h = "<div class=\"tablebox\">\n<table class=\"leaderboard metrics\" id=\"" + html_escape(id) +
                  "\">\n<caption>" + html_escape(d.name) + " <span class=\"note\">" + std::to_string(d.queries) +
                  " queries, " + std::to_string(d.refs) + " references, " + std::to_string(d.true_negatives) +
                  " true negatives</span></caption>\n<thead><tr><th scope=\"col\">Technique</th>";
  for (const auto& m : board.metrics) h += column_head(m);
  h += "</tr></thead>\n<tbody>\n";
  const std::string dataset_attr = " data-dataset=\"" + html_escape(d.name) + "\"";
  for (std::size_t t = 0; t < board.techniques.size(); ++t) {
    const std::string technique = html_escape(board.techniques[t]);
    h += "<tr><th scope=\"row\">" + technique + "</th>";
    for (std::size_t m = 0; m < board.metrics.size(); ++m)
      h += value_cell(board.cells[t][m],
                      dataset_attr + " data-technique=\"" + technique + "\" data-metric=\"" +
                          html_escape(board.metrics[m].key) + "\"",
                      board.metrics[m].unit);
    h += "</tr>\n";
  }
  return h + "</tbody>\n</table>\n</div>\n";
}

std::string leaderboard_legend_html(const std::vector<results::MetricColumn>& metrics) {
  std::string h = "<dl class=\"legend\">\n";
  for (const auto& m : metrics)
    h += "<dt>" + html_escape(m.label) + "</dt><dd>" + html_escape(m.description) + "</dd>\n";
  return h + "</dl>\n";
}

}  // namespace vprbench::report
