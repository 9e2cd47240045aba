#pragma once
// The leaderboard tables: one per metric column of results/metric_table.h, datasets as rows, techniques as
// columns, the best value of each row marked (by the column's direction; ties are all best; missing values
// never are).
#include <string>
#include <vector>

#include "vprbench/results/metric_table.h"
#include "vprbench/results/run_record.h"

namespace vprbench::report {

struct LeaderboardCell {
  MetricValue value;  // undefined_reason set when missing (including "not run on this dataset")
  bool best = false;
};

struct Leaderboard {
  const results::MetricColumn* metric = nullptr;
  std::vector<std::string> datasets, techniques;
  std::vector<std::vector<LeaderboardCell>> cells;  // [dataset][technique]
};

Leaderboard build_leaderboard(const results::ResultsDocument& data, const results::MetricColumn& metric);

// The table as an HTML fragment. Each value cell carries data-dataset, data-technique and data-metric
// attributes; the best cells have class "best" and their value in <b>; a missing value shows "—" with the
// reason as its title (tooltip).
std::string leaderboard_html(const Leaderboard& board);

}  // namespace vprbench::report
