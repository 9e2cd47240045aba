#include "vprbench/pipeline/sweep_console.h"

#include <cstdio>

#include "vprbench/core/number_text.h"
#include "vprbench/core/text_table.h"

namespace vprbench::pipeline {

namespace {

std::string param_sweep_score_text(const std::optional<double>& v) { return v ? fixed_text(*v, 3) : std::string("—"); }

// Milliseconds to 4 significant digits: t_m is often a few microseconds, t_e hundreds of milliseconds.
std::string param_sweep_ms_text(const std::optional<double>& seconds) {
  if (!seconds) return "—";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", *seconds * 1e3);
  return text;
}

}  // namespace

std::string sweep_table(const results::SweepDocument& d) {
  std::vector<std::vector<std::string>> rows;
  rows.push_back({d.parameter_label(), "AUC-PR", "R@1", "bytes", "t_e (ms)", "t_m (ms)"});
  for (const auto& p : d.points)
    rows.push_back({results::SweepDocument::value_label(p), param_sweep_score_text(p.auc_pr),
                    param_sweep_score_text(p.recall_at_1), p.bytes ? std::to_string(*p.bytes) : std::string("—"),
                    param_sweep_ms_text(p.encode_s), param_sweep_ms_text(p.match_s)});
  std::string out = "sweep of " + d.parameter_label() + " of " + d.technique + " on " + d.dataset + " (protocol " +
                    d.protocol + "):\n";
  return out + text_table(rows, "  ");
}

}  // namespace vprbench::pipeline
