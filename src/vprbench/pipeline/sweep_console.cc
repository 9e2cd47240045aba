#include "vprbench/pipeline/sweep_console.h"

#include <cstdio>

#include "vprbench/core/number_text.h"
#include "vprbench/core/text_table.h"
#include "vprbench/pipeline/console_cells.h"

namespace vprbench::pipeline {

std::string sweep_table(const results::SweepDocument& d) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header{d.parameter_label()};
  for (const auto& m : d.metrics) header.push_back(results::short_label(m));
  for (const char* h : {"bytes", "t_e (ms)", "t_m (ms)"}) header.push_back(h);
  rows.push_back(std::move(header));
  for (const auto& p : d.points) {
    std::vector<std::string> row{results::SweepDocument::value_label(p)};
    for (std::size_t m = 0; m < d.metrics.size(); ++m)
      row.push_back(score_cell(m < p.metrics.size() ? p.metrics[m] : std::nullopt));
    row.push_back(p.bytes ? std::to_string(*p.bytes) : std::string("—"));
    row.push_back(milliseconds_cell(p.encode_s));
    row.push_back(milliseconds_cell(p.match_s));
    rows.push_back(std::move(row));
  }
  std::string out = "sweep of " + d.parameter_label() + " of " + d.technique + " on " + d.dataset + " (protocol " +
                    d.protocol + "):\n";
  return out + text_table(rows, "  ");
}

}  // namespace vprbench::pipeline
