#include "vprbench/analysis/run_statistics.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "vprbench/core/error.h"
#include "vprbench/core/parallel.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/metrics/statistics/holm.h"
#include "vprbench/metrics/statistics/mcnemar.h"
#include "vprbench/results/per_query_csv.h"

namespace vprbench::analysis {

namespace {

// The Ns of RecallRate@N that the leaderboard shows and that pairs are compared on.
constexpr int kComparedRecallAt[] = {1, 5, 10};

bool statistics_has_recall_at(const RunSample& sample, int n) {
  return std::find(sample.recall_at.begin(), sample.recall_at.end(), n) != sample.recall_at.end();
}

// The resampled queries as a ranking list and ground truth of their own, for compute_metrics.
struct ResampledQueries {
  std::vector<QueryRanking> rankings;
  GroundTruth ground_truth;
};

ResampledQueries statistics_resample(const RunSample& sample, const std::vector<std::size_t>& indices) {
  ResampledQueries out;
  out.rankings.reserve(indices.size());
  out.ground_truth.refs.reserve(indices.size());
  for (const std::size_t q : indices) {
    out.rankings.push_back(sample.rankings[q]);
    out.ground_truth.refs.push_back(sample.ground_truth.refs[q]);
  }
  return out;
}

bool statistics_same_queries(const RunSample& a, const RunSample& b) {
  return a.ground_truth.refs == b.ground_truth.refs && a.num_refs == b.num_refs;
}

std::vector<bool> statistics_top1_correct(const RunSample& sample) {
  std::vector<bool> correct(sample.rankings.size());
  for (std::size_t q = 0; q < correct.size(); ++q)
    correct[q] =
        std::isfinite(sample.rankings[q].top1_score) && sample.ground_truth.contains(q, sample.rankings[q].top1_ref);
  return correct;
}

}  // namespace

void StatisticsOptions::check() const {
  if (!(confidence > 0.0 && confidence < 1.0))
    throw Error("--confidence: must be in (0, 1), got " + std::to_string(confidence));
  if (block_length && *block_length == 0) throw Error("--block-length: must be at least 1 (1 = iid bootstrap)");
}

std::size_t auto_block_length(std::size_t queries) {
  if (queries == 0) return 1;
  // The cube root in doubles can land a hair above an integer (e.g. 125 -> 5.0000000001): round that away.
  const double root = std::cbrt(static_cast<double>(queries));
  const auto rounded = static_cast<std::size_t>(std::llround(root));
  if (rounded * rounded * rounded == queries) return rounded;
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(root)));
}

std::string block_length_rule(const StatisticsOptions& options) {
  return options.block_length ? "fixed: " + std::to_string(*options.block_length) : "auto: ceil(Q^(1/3))";
}

RunSample sample_from_run(const results::RunRecord& run, const std::filesystem::path& outdir) {
  if (run.per_query_csv.empty())
    throw Error(run.technique.name + " on " + run.dataset.name + ": results.json names no per-query CSV");
  const std::filesystem::path file = outdir / run.per_query_csv;
  if (!std::filesystem::exists(file)) throw Error(file.string() + ": not found (the per-query CSV of the run)");
  const std::vector<results::PerQueryRow> rows = results::read_per_query_csv(file);
  if (rows.size() != run.dataset.queries)
    throw Error(file.string() + ": " + std::to_string(rows.size()) + " rows, but the dataset has " +
                std::to_string(run.dataset.queries) + " queries");
  RunSample sample;
  sample.technique = run.technique.name;
  sample.num_refs = run.dataset.refs;
  sample.protocol = parse_protocol(run.protocol);
  for (const auto& [n, value] : run.metrics.recall_at_n) sample.recall_at.push_back(n);
  sample.rankings.resize(rows.size());
  sample.ground_truth.refs.resize(rows.size());
  for (std::size_t q = 0; q < rows.size(); ++q) {
    const results::PerQueryRow& row = rows[q];
    if (row.query != q)
      throw Error(file.string() + ": row " + std::to_string(q + 1) + " is query " + std::to_string(row.query) +
                  ", expected " + std::to_string(q) + " (rows must be in query order)");
    if (!row.ground_truth_ranks)
      throw Error(file.string() + ": no ground_truth_ranks for query " + std::to_string(q) +
                  " (written by an older vprbench: re-run the technique to get statistics)");
    QueryRanking& r = sample.rankings[q];
    r.top1_ref = row.top1_ref;
    r.top1_score = std::isnan(row.score) ? -INFINITY : row.score;
    r.gt_ranks = *row.ground_truth_ranks;
    sample.ground_truth.refs[q] = row.ground_truth;
  }
  return sample;
}

std::vector<results::MetricColumn> bootstrapped_columns(const RunSample& sample) {
  using results::MetricId;
  std::vector<results::MetricColumn> columns = {results::metric_column(MetricId::kAucPr),
                                                results::metric_column(MetricId::kAccuracy)};
  for (const int n : sample.recall_at) columns.push_back(results::recall_at_column(n));
  for (const MetricId id : {MetricId::kExtendedPrecision, MetricId::kF1Max, MetricId::kMap})
    columns.push_back(results::metric_column(id));
  return columns;
}

std::vector<results::MetricColumn> compared_columns(const RunSample& sample) {
  using results::MetricId;
  std::vector<results::MetricColumn> columns = {results::metric_column(MetricId::kAucPr)};
  for (const int n : kComparedRecallAt)
    if (statistics_has_recall_at(sample, n)) columns.push_back(results::recall_at_column(n));
  for (const MetricId id : {MetricId::kExtendedPrecision, MetricId::kF1Max, MetricId::kMap})
    columns.push_back(results::metric_column(id));
  return columns;
}

BootstrappedRun bootstrap_run(RunSample sample, const StatisticsOptions& options) {
  options.check();
  if (sample.rankings.empty()) throw Error(sample.technique + ": no queries to bootstrap");
  BootstrappedRun out;
  out.sample = std::move(sample);
  out.columns = bootstrapped_columns(out.sample);
  const RunSample& s = out.sample;
  MetricsOptions metrics;
  metrics.protocol = s.protocol;
  metrics.recall_at = s.recall_at;
  const auto statistics = [&](const std::vector<std::size_t>& indices) {
    const ResampledQueries resampled = statistics_resample(s, indices);
    results::RunRecord record;  // the columns read their value out of a record, as everywhere else
    record.metrics = compute_metrics(resampled.rankings, resampled.ground_truth, s.num_refs, {}, metrics);
    std::vector<double> values;
    values.reserve(out.columns.size());
    for (const auto& column : out.columns) {
      const MetricValue v = column.get(record);
      values.push_back(v.value ? *v.value : std::nan(""));
    }
    return values;
  };
  stats::BootstrapOptions bootstrap;
  bootstrap.replicates = options.replicates;
  bootstrap.seed = options.seed;
  bootstrap.confidence = options.confidence;
  bootstrap.block_length = options.block_length.value_or(auto_block_length(s.rankings.size()));
  out.replicates = stats::bootstrap_replicates(s.rankings.size(), statistics, out.columns.size(), bootstrap);
  return out;
}

results::MetricIntervals intervals_of(const BootstrappedRun& run) {
  results::MetricIntervals out;
  for (std::size_t i = 0; i < run.columns.size(); ++i) {
    const stats::BootstrapInterval interval = stats::interval_of(run.replicates, i);
    out[run.columns[i].key] = {interval.lower, interval.upper, interval.replicates};
  }
  return out;
}

PairComparison compare_runs(const BootstrappedRun& a, const BootstrappedRun& b) {
  if (!statistics_same_queries(a.sample, b.sample))
    throw Error("compare: " + a.sample.technique + " and " + b.sample.technique +
                " were not run on the same queries and ground truth");
  PairComparison out;
  const auto index_in = [](const BootstrappedRun& run, const std::string& key) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < run.columns.size(); ++i)
      if (run.columns[i].key == key) return i;
    return std::nullopt;
  };
  for (const auto& column : compared_columns(a.sample)) {
    const auto ia = index_in(a, column.key), ib = index_in(b, column.key);
    if (!ia || !ib) continue;
    const stats::PairedBootstrapResult test = stats::paired_difference_of(a.replicates, *ia, b.replicates, *ib);
    out.paired.push_back({a.sample.technique, b.sample.technique, column.key, test.estimate, test.lower, test.upper,
                          test.p_value, test.p_value, test.replicates});
  }
  const stats::McNemarResult m =
      stats::mcnemar_exact(statistics_top1_correct(a.sample), statistics_top1_correct(b.sample));
  out.mcnemar = {a.sample.technique, b.sample.technique, m.b, m.c, m.p_value, m.p_value};
  return out;
}

std::vector<std::string> compute_statistics(results::ResultsDocument& document, const std::filesystem::path& outdir,
                                            const StatisticsOptions& options) {
  options.check();
  std::vector<std::string> notes;
  results::StatisticsRecord record;
  record.replicates = options.replicates;
  record.seed = options.seed;
  record.confidence = options.confidence;
  record.block_length_rule = block_length_rule(options);
  for (const std::string& dataset : document.datasets()) {
    std::vector<results::RunRecord*> runs;
    for (auto& run : document.runs)
      if (run.dataset.name == dataset) runs.push_back(&run);
    // Bootstrap every run of the dataset (in parallel: each is independent), keeping those that can serve.
    std::vector<std::optional<BootstrappedRun>> booted(runs.size());
    std::vector<std::string> failures(runs.size());
    parallel_for_index(runs.size(), resolve_threads(options.threads), [&](std::size_t i) {
      try {
        booted[i] = bootstrap_run(sample_from_run(*runs[i], outdir), options);
      } catch (const Error& e) {
        failures[i] = e.what();
      }
    });
    std::vector<const BootstrappedRun*> usable;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (!booted[i]) {
        notes.push_back("statistics: " + runs[i]->technique.name + " on " + dataset + " left out: " + failures[i]);
        runs[i]->intervals.clear();
        continue;
      }
      runs[i]->intervals = intervals_of(*booted[i]);
      usable.push_back(&*booted[i]);
    }
    if (usable.empty()) continue;
    results::DatasetStatistics stats_of_dataset;
    stats_of_dataset.dataset = dataset;
    stats_of_dataset.queries = usable.front()->sample.rankings.size();
    stats_of_dataset.block_length = usable.front()->replicates.options.block_length;
    for (std::size_t i = 0; i < usable.size(); ++i)
      for (std::size_t j = i + 1; j < usable.size(); ++j) {
        PairComparison pair = compare_runs(*usable[i], *usable[j]);
        for (auto& t : pair.paired) stats_of_dataset.paired.push_back(std::move(t));
        stats_of_dataset.mcnemar.push_back(std::move(pair.mcnemar));
      }
    // Holm over the pairs, one family per metric, and one for McNemar.
    std::map<std::string, std::vector<results::PairedMetricTest*>> families;
    for (auto& t : stats_of_dataset.paired) families[t.metric].push_back(&t);
    for (auto& [metric, tests] : families) {
      std::vector<double> p;
      for (const auto* t : tests) p.push_back(std::isnan(t->p_value) ? 1.0 : t->p_value);
      const std::vector<double> adjusted = stats::holm_adjust(p);
      for (std::size_t k = 0; k < tests.size(); ++k) tests[k]->p_holm = adjusted[k];
    }
    std::vector<double> p;
    for (const auto& t : stats_of_dataset.mcnemar) p.push_back(t.p_value);
    const std::vector<double> adjusted = stats::holm_adjust(p);
    for (std::size_t k = 0; k < adjusted.size(); ++k) stats_of_dataset.mcnemar[k].p_holm = adjusted[k];
    // A dataset of one technique has no pairs to test, which needs no saying; one whose others were left out does.
    if (usable.size() < 2 && runs.size() >= 2)
      notes.push_back("statistics: " + dataset + ": only " + std::to_string(usable.size()) + " of " +
                      std::to_string(runs.size()) + " techniques could be bootstrapped: intervals, no pairs");
    record.datasets.push_back(std::move(stats_of_dataset));
  }
  document.statistics = std::move(record);
  return notes;
}

}  // namespace vprbench::analysis
