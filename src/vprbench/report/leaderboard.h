#pragma once
// The leaderboard: one wide table per dataset, techniques as rows and the metrics of
// results::leaderboard_columns() as columns, so a technique is read across its row and a metric down its
// column (it replaced one narrow table per metric stacked down the page). The best value of each column is
// marked by the column's direction; ties are all best; missing values never are. Where results.json holds the
// statistics (docs/metrics.md, "Statistics"), a cell shows its run's interval under the value, and a single
// best value counts as significant only when its paired test against the runner-up gives p < 0.05.
#include <optional>
#include <string>
#include <vector>

#include "vprbench/results/metric_table.h"
#include "vprbench/results/run_record.h"

namespace vprbench::report {

struct LeaderboardCell {
  MetricValue value;  // undefined_reason set when missing (including "not run on this dataset")
  bool best = false;
  std::optional<results::MetricInterval> interval;  // the run's bootstrap interval for this column
  // A single best value tested against the runner-up (the next value down; the largest p when several share it):
  // `significant` is false when p >= 0.05. Ties are never tested (they stay marked as ties); without statistics
  // for the column, `runner_up` is empty and the best stays marked as before.
  std::string runner_up;
  double p_vs_runner_up = 0.0;
  std::size_t p_replicates = 0;  // the test's resamples (a p of 0 reads "< 2 / replicates")
  bool significant = true;
};

struct Leaderboard {
  results::DatasetFacts dataset;  // as the dataset's first run saw it
  // Every technique of the document, in run order: one not run on this dataset keeps its row, all missing.
  std::vector<std::string> techniques;
  std::vector<results::MetricColumn> metrics;
  std::vector<std::vector<LeaderboardCell>> cells;  // [technique][metric]
};

// `dataset` must be one of data.datasets().
Leaderboard build_leaderboard(const results::ResultsDocument& data, const std::string& dataset,
                              const std::vector<results::MetricColumn>& metrics = results::leaderboard_columns());

// The table as an HTML fragment, in a box that scrolls sideways on its own when the page is narrower than
// the table; `id` is the table's anchor. Each value cell carries data-dataset, data-technique and data-metric
// attributes; the best cells have class "best" and their value in <b> (a best not significantly better than its
// runner-up: class "best-ns", not bold, the test in its title); an interval follows as <span class="ci">; a
// missing value shows "—" with the
// reason as its title (tooltip). Column heads carry the metric's description as their title.
std::string leaderboard_html(const Leaderboard& board, const std::string& id);

// What each column means (label and description), once below all the tables.
std::string leaderboard_legend_html(const std::vector<results::MetricColumn>& metrics = results::leaderboard_columns());

}  // namespace vprbench::report
