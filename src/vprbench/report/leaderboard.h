#pragma once
// The leaderboard tables: one per metric, datasets as rows, techniques as columns, the best value of each row
// marked (the largest, or the smallest for times and sizes; ties are all best; missing values never are).
#include <functional>
#include <string>
#include <vector>

#include "vprbench/report/report_data.h"

namespace vprbench::report {

enum class Better { kHigher, kLower };

struct LeaderboardMetric {
  std::string id;     // stable key, used in the HTML (data-metric) and for anchors
  std::string title;  // "AUC-PR", "t_e (ms per query)", ...
  std::string description;
  Better better = Better::kHigher;
  std::function<MaybeValue(const RunData&)> value;
  std::function<std::string(double)> format;
};

// AUC-PR, RecallRate@1/5/10, EP, AUC-ROC, t_e, t_m, descriptor size.
const std::vector<LeaderboardMetric>& leaderboard_metrics();

struct LeaderboardCell {
  MaybeValue value;  // reason set when missing (including "not run on this dataset")
  bool best = false;
};

struct Leaderboard {
  const LeaderboardMetric* metric = nullptr;
  std::vector<std::string> datasets, techniques;
  std::vector<std::vector<LeaderboardCell>> cells;  // [dataset][technique]
};

Leaderboard build_leaderboard(const ReportData& data, const LeaderboardMetric& metric);

// The table as an HTML fragment. Each value cell carries data-dataset, data-technique and data-metric
// attributes; the best cells have class "best" and their value in <b>; a missing value shows "—" with the
// reason as its title (tooltip).
std::string leaderboard_html(const Leaderboard& board);

}  // namespace vprbench::report
