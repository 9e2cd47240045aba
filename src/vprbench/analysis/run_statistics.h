#pragma once
// The statistics of an evaluation (docs/metrics.md, "Statistics"): a seeded bootstrap over queries
// gives each run an interval for AUC-PR, accuracy, every RecallRate@N, EP, F1-max and mAP; paired tests on the
// same queries compare every two techniques of a dataset: a paired bootstrap of each metric's difference and
// McNemar's exact test on top-1 correctness, each with Holm-adjusted p-values over the dataset's pairs.
//
// Every value is recomputed by the metrics' own code (compute_metrics) on each resample and read through the
// metric table, so an interval's estimate is the run's reported value. The evidence is each run's per-query
// CSV (its top-1, score and ground-truth ranks), so a resumed or appended folder gets the same statistics as
// one made in a single go, and `vprbench compare` gets them from any finished folder.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/core/protocol.h"
#include "vprbench/dataset/ground_truth.h"
#include "vprbench/metrics/statistics/bootstrap.h"
#include "vprbench/results/metric_table.h"
#include "vprbench/results/run_record.h"
#include "vprbench/search/query_ranking.h"

namespace vprbench::analysis {

struct StatisticsOptions {
  std::size_t replicates = 1000;            // 0 = no statistics
  std::uint64_t seed = 0;                   // the same seed gives the same intervals
  double confidence = 0.95;                 // of every interval
  std::optional<std::size_t> block_length;  // moving-block length; nullopt = auto_block_length(Q)
  int threads = 0;                          // runs bootstrapped in parallel; 0 = all cores

  bool enabled() const { return replicates > 0; }
  void check() const;  // throws vprbench::Error naming the bad option (--bootstrap, --confidence, --block-length)
};

// The default block length: ceil(Q^(1/3)), the usual order for a moving-block bootstrap of a mean (Hall,
// Horowitz and Jing 1995), so that queries within a few frames of each other stay together; at least 1.
std::size_t auto_block_length(std::size_t queries);
// "auto: ceil(Q^(1/3))" or "fixed: L", as results.json records it.
std::string block_length_rule(const StatisticsOptions& options);

// What the statistics need of one run: each query's top-1 and the ranks of its ground-truth refs.
struct RunSample {
  std::string technique;
  std::vector<QueryRanking> rankings;  // top-1 ref and score, gt_ranks, non-finite counts; no top-K lists
  GroundTruth ground_truth;
  std::size_t num_refs = 0;
  Protocol protocol = Protocol::kStandard;
  std::vector<int> recall_at;  // the Ns the run reported
};

// From a run's per-query CSV (run.per_query_csv, relative to `outdir`). Throws vprbench::Error naming the file
// when it is missing, malformed, of another length than the run's dataset, or written before the
// ground_truth_ranks column existed.
RunSample sample_from_run(const results::RunRecord& run, const std::filesystem::path& outdir);

// The metric-table columns every run gets an interval for: AUC-PR, accuracy, RecallRate@N for each of the
// sample's Ns, EP, F1-max, mAP.
std::vector<results::MetricColumn> bootstrapped_columns(const RunSample& sample);
// The columns compared between techniques: AUC-PR, RecallRate@1/5/10 (those reported), EP, F1-max, mAP.
std::vector<results::MetricColumn> compared_columns(const RunSample& sample);

// A run with its columns' values on the original queries and on every resample.
struct BootstrappedRun {
  RunSample sample;
  std::vector<results::MetricColumn> columns;  // bootstrapped_columns(sample)
  stats::BootstrapReplicates replicates;       // statistic i = columns[i]
};
BootstrappedRun bootstrap_run(RunSample sample, const StatisticsOptions& options);

// Intervals of a run, by column key.
results::MetricIntervals intervals_of(const BootstrappedRun& run);

// A against B on the same queries: one paired bootstrap test per compared column present in both, and
// McNemar's exact test on top-1 correctness; p_holm is left equal to p_value (a single pair). Throws
// vprbench::Error when the two are not of the same queries and ground truth, or not resampled alike.
struct PairComparison {
  std::vector<results::PairedMetricTest> paired;
  results::McNemarTest mcnemar;
};
PairComparison compare_runs(const BootstrappedRun& a, const BootstrappedRun& b);

// Fills every run's intervals and document.statistics (all pairs of each dataset, Holm over the pairs of each
// metric and over the McNemar tests). Runs whose per-query CSV cannot serve are left without intervals and
// named in the returned notes; so are datasets with fewer than two usable runs (no pairs).
std::vector<std::string> compute_statistics(results::ResultsDocument& document, const std::filesystem::path& outdir,
                                            const StatisticsOptions& options);

}  // namespace vprbench::analysis
