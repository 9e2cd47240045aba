#include "vprbench/pipeline/gt_sweep_console.h"

#include "vprbench/core/number_text.h"
#include "vprbench/core/text_table.h"
#include "vprbench/pipeline/console_cells.h"

namespace vprbench::pipeline {

namespace {

std::string gt_sweep_console_heading(const results::GtSweepDocument& d, const results::GtSweepOrientation& o) {
  std::string h = d.dataset_name;
  h.append(", orientation ").append(o.name).append(" (").append(std::to_string(o.num_queries));
  h.append(" queries x ").append(std::to_string(o.num_refs)).append(" refs), centre ").append(d.centre);
  h.append(", protocol ").append(d.protocol);
  return h;
}

std::string gt_sweep_top_text(const std::vector<std::string>& top, const std::string& label) {
  if (top.empty()) return "— (no " + label + " defined)";
  std::string s;
  for (std::size_t i = 0; i < top.size(); ++i) s.append(i ? " = " : "").append(top[i]);
  return s;
}

}  // namespace

std::string gt_sweep_tau_text(const MetricValue& tau) {
  if (tau.value) return fixed_text(*tau.value, 3);
  std::string s = "undefined (";
  return s.append(tau.undefined_reason).append(")");
}

std::string gt_sweep_auc_table(const results::GtSweepDocument& d, const results::GtSweepOrientation& o) {
  std::vector<std::vector<std::string>> rows;
  const std::size_t rank = d.rank_by_index();
  std::vector<std::string> header{results::short_label(d.rank_by)};
  for (const auto& level : o.levels)
    header.push_back(level.tolerance ? std::string("k=").append(level.tolerance_text()) : "given");
  rows.push_back(std::move(header));
  for (std::size_t t = 0; t < d.techniques.size(); ++t) {
    std::vector<std::string> row{d.techniques[t].name};
    for (const auto& level : o.levels) {
      const MetricValue v = t < level.scores.size() && rank < level.scores[t].values.size()
                                ? level.scores[t].values[rank]
                                : MetricValue{};
      row.push_back(score_cell(v));
    }
    rows.push_back(std::move(row));
  }
  return gt_sweep_console_heading(d, o) + "\n" + text_table(rows, "  ");
}

std::string gt_sweep_stability_table(const results::GtSweepDocument& d, const results::GtSweepOrientation& o) {
  const std::string label = results::short_label(d.rank_by);
  std::vector<std::vector<std::string>> rows{{"tolerance", "GT pairs", "tau-b vs given",
                                              "top technique (" + label + ")", "changed vs previous",
                                              "changed vs given"}};
  for (std::size_t i = 0; i < o.levels.size(); ++i) {
    const auto& level = o.levels[i];
    const auto& s = level.stability;
    rows.push_back({level.tolerance_text(), std::to_string(level.gt_pairs), gt_sweep_tau_text(s.tau_b),
                    gt_sweep_top_text(s.top, label),
                    !s.top_changed_vs_previous   ? "—"
                    : *s.top_changed_vs_previous ? "yes"
                                                 : "no",
                    i > 0 ? (s.top_changed_vs_given ? "yes" : "no") : "—"});
  }
  std::string out = "Rank stability, ";
  return out.append(gt_sweep_console_heading(d, o)).append("\n").append(text_table(rows, "  "));
}

}  // namespace vprbench::pipeline
