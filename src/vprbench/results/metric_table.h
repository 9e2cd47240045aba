#pragma once
// THE metric table: every metric a run reports, with its results.json key, its label, which direction is
// better, its unit and how to get it from a run record. Every writer and reader of results (results.json,
// summary.csv), the leaderboard and the figures go through this table, so a metric key is spelled once,
// here. Adding a metric: a file in metrics/ that computes it (and its field in Metrics), one row in
// metric_table.cc, one test (docs/architecture.md).
#include <functional>
#include <string>
#include <vector>

#include "vprbench/metrics/metrics.h"
#include "vprbench/results/run_record.h"

namespace vprbench::results {

enum class Direction { kHigherIsBetter, kLowerIsBetter };

// How a value is measured, which also decides how the report prints it.
enum class Unit {
  kScore,    // a fraction or score, printed with 3 decimals
  kSeconds,  // printed in milliseconds
  kBytes,    // printed in B / KiB / MiB
};

enum class MetricId {
  kAucPr,
  kAucRoc,
  kAccuracy,
  kRecallAt100Precision,
  kRecallAt95Precision,
  kExtendedPrecision,
  kF1Max,
  kMap,
  kPcu,
  kRmf,
  kTmf,
  // Derived from the run's timing and descriptor facts (not stored in results.json's "metrics" object).
  kEncodeTime,
  kMatchTime,
  kDescriptorBytes,
};

struct MetricColumn {
  std::string key;          // results.json key in "metrics" (stored) or a stable id (derived, RecallRate@N)
  std::string label;        // "AUC-PR", "RecallRate@5", ...
  std::string description;  // one sentence, shown in the report
  Direction direction = Direction::kHigherIsBetter;
  Unit unit = Unit::kScore;
  // The value, or an undefined value whose reason says why (never throws).
  std::function<MetricValue(const RunRecord&)> get;
  // Stored metrics only: where the value lives in Metrics (the reader writes through it).
  MetricValue Metrics::*field = nullptr;

  bool stored() const { return field != nullptr; }
};

// The metrics of results.json's "metrics" object, in the order they are written.
const std::vector<MetricColumn>& stored_metrics();
// One row of the table by id.
const MetricColumn& metric_column(MetricId id);
// RecallRate@N for one N; its value lives under the key recall_at_n_key() as {"N": value}.
MetricColumn recall_at_column(int n);
const std::string& recall_at_n_key();
// The columns of the report's leaderboard, in order.
const std::vector<MetricColumn>& leaderboard_columns();

// A column of the table by identity, RecallRate@N included: what a record that keeps a chosen list of metrics
// holds (sweep.json's points, gt_sweep.json's levels, with their values aligned to the list), and what
// `--rank-by` names.
struct MetricRef {
  MetricId id = MetricId::kAucPr;
  int recall_n = 0;  // > 0: RecallRate@N (`id` is then not used)

  static MetricRef of(MetricId id) { return {id, 0}; }
  static MetricRef recall_at(int n) { return {MetricId::kAucPr, n}; }
  bool operator==(const MetricRef& other) const {
    return recall_n == other.recall_n && (recall_n > 0 || id == other.id);
  }
};

// The row of `ref` (recall_at_column(n) for RecallRate@N).
MetricColumn column_of(const MetricRef& ref);
// The label of a narrow table column: "R@5" for RecallRate@5, else the row's label.
std::string short_label(const MetricRef& ref);
// The ref of a key of the table: any stored or derived key, or recall_at_N for N >= 1. Throws vprbench::Error
// "<what>: no metric 'x' (known: auc_pr, ..., recall_at_N)".
MetricRef metric_ref_of_key(const std::string& key, const std::string& what);
// The position of `ref` in `refs`, or refs.size() when it is not there.
std::size_t index_of(const std::vector<MetricRef>& refs, const MetricRef& ref);

}  // namespace vprbench::results
