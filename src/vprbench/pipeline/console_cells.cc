#include "vprbench/pipeline/console_cells.h"

#include <cstdio>

#include "vprbench/core/number_text.h"

namespace vprbench::pipeline {

std::string score_cell(const std::optional<double>& value, int decimals) {
  return value ? fixed_text(*value, decimals) : std::string("—");
}

std::string score_cell(const MetricValue& value, int decimals) { return score_cell(value.value, decimals); }

std::string milliseconds_cell(const std::optional<double>& seconds) {
  if (!seconds) return "—";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", *seconds * 1e3);
  return text;
}

std::string seconds_cell(double s) {
  if (!(s >= 0)) return "—";
  if (s >= 1) return fixed_text(s, 3) + " s";
  if (s >= 1e-3) return fixed_text(s * 1e3, 3) + " ms";
  return fixed_text(s * 1e6, 2) + " µs";
}

std::vector<std::string> metric_headers(const std::vector<results::MetricRef>& metrics) {
  std::vector<std::string> out;
  for (const auto& m : metrics) out.push_back(results::short_label(m));
  return out;
}

std::vector<std::string> metric_cells(const results::RunRecord& run, const std::vector<results::MetricRef>& metrics,
                                      int decimals) {
  std::vector<std::string> out;
  for (const auto& m : metrics) out.push_back(score_cell(results::column_of(m).get(run), decimals));
  return out;
}

}  // namespace vprbench::pipeline
