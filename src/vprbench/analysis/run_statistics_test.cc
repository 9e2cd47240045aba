// The statistics of an evaluation: every interval's estimate is the metric the run reports (through the
// per-query CSV), the seed decides the draws, a technique against itself differs by nothing, McNemar counts
// and p-values by hand, a clear winner is significant, Holm never lowers a p-value, and runs that cannot serve
// are named.
#include "vprbench/analysis/run_statistics.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "vprbench/metrics/metrics.h"
#include "vprbench/results/per_query_csv.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::analysis {
namespace {

namespace fs = std::filesystem;

// n queries, ground truth q -> {q} (every 7th query a true negative); query q right when right(q), with
// confidence conf(q); a wrong query's ground-truth ref ranks second.
template <class Right, class Confidence>
RunSample statistics_sample(const std::string& name, std::size_t n, Right right, Confidence conf) {
  RunSample s;
  s.technique = name;
  s.num_refs = n;
  s.recall_at = {1, 5};
  s.rankings.resize(n);
  s.ground_truth.refs.resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    QueryRanking& r = s.rankings[q];
    const bool negative = q % 7 == 6;
    if (!negative) s.ground_truth.refs[q] = {static_cast<int>(q)};
    r.top1_ref = static_cast<int>(right(q) && !negative ? q : (q + 1) % n);
    r.top1_score = conf(q);
    if (!negative) r.gt_ranks = {right(q) ? std::size_t{0} : std::size_t{1}};
  }
  return s;
}

RunSample mixed_sample(const std::string& name, std::size_t n, std::size_t offset) {
  return statistics_sample(
      name, n, [offset](std::size_t q) { return (q * 7 + offset) % 5 < 3; },
      [offset](std::size_t q) { return 0.1 + 0.8 * static_cast<double>((q * 13 + offset) % 17) / 17.0; });
}

StatisticsOptions few_replicates(std::size_t replicates = 200) {
  StatisticsOptions options;
  options.replicates = replicates;
  options.seed = 7;
  return options;
}

TEST(RunStatistics, AutoBlockLengthIsTheCeilingOfTheCubeRoot) {
  EXPECT_EQ(auto_block_length(1), 1u);
  EXPECT_EQ(auto_block_length(8), 2u);
  EXPECT_EQ(auto_block_length(9), 3u);
  EXPECT_EQ(auto_block_length(111), 5u);  // corridor: 4.8 -> 5
  EXPECT_EQ(auto_block_length(125), 5u);
  EXPECT_EQ(auto_block_length(126), 6u);
  EXPECT_EQ(auto_block_length(1000), 10u);
  EXPECT_EQ(block_length_rule(StatisticsOptions{}), "auto: ceil(Q^(1/3))");
}

TEST(RunStatistics, EstimatesAreTheMetricsTheRunReportsThroughItsPerQueryCsv) {
  for (const Protocol protocol : {Protocol::kStandard, Protocol::kVprBench}) {
    const RunSample made = mixed_sample("A", 40, 0);
    MetricsOptions metrics;
    metrics.protocol = protocol;
    metrics.recall_at = made.recall_at;
    results::RunRecord run;
    run.technique.name = "A";
    run.dataset.name = "ds";
    run.dataset.queries = 40;
    run.dataset.refs = 40;
    run.protocol = protocol_name(protocol);
    run.metrics = compute_metrics(made.rankings, made.ground_truth, made.num_refs, {}, metrics);
    testing::TempDir dir;
    run.per_query_csv = "per_query/ds/A.csv";
    fs::create_directories(dir.path() / "per_query" / "ds");
    results::write_per_query_csv(dir.path() / run.per_query_csv,
                                 results::per_query_rows(made.rankings, made.ground_truth, 5));
    const BootstrappedRun booted = bootstrap_run(sample_from_run(run, dir.path()), few_replicates(20));
    ASSERT_EQ(booted.columns.size(), 7u);  // AUC-PR, accuracy, R@1, R@5, EP, F1, mAP
    for (std::size_t i = 0; i < booted.columns.size(); ++i) {
      const MetricValue reported = booted.columns[i].get(run);
      ASSERT_TRUE(reported.value) << booted.columns[i].key;
      EXPECT_EQ(booted.replicates.estimates[i], *reported.value)
          << booted.columns[i].key << " under " << protocol_name(protocol);
    }
  }
}

TEST(RunStatistics, TheSeedDecidesTheIntervals) {
  const RunSample s = mixed_sample("A", 60, 1);
  const auto first = intervals_of(bootstrap_run(s, few_replicates()));
  const auto again = intervals_of(bootstrap_run(s, few_replicates()));
  StatisticsOptions other = few_replicates();
  other.seed = 8;
  const auto different = intervals_of(bootstrap_run(s, other));
  ASSERT_EQ(first.size(), again.size());
  bool any_differs = false;
  for (const auto& [key, interval] : first) {
    EXPECT_EQ(interval.lower, again.at(key).lower) << key;
    EXPECT_EQ(interval.upper, again.at(key).upper) << key;
    any_differs |= interval.lower != different.at(key).lower || interval.upper != different.at(key).upper;
    EXPECT_LE(interval.lower, interval.upper) << key;
  }
  EXPECT_TRUE(any_differs);
}

TEST(RunStatistics, ATechniqueAgainstItselfDiffersByNothing) {
  const BootstrappedRun a = bootstrap_run(mixed_sample("A", 30, 2), few_replicates());
  BootstrappedRun b = a;
  b.sample.technique = "B";
  const PairComparison pair = compare_runs(a, b);
  ASSERT_FALSE(pair.paired.empty());
  for (const auto& t : pair.paired) {
    EXPECT_EQ(t.difference, 0.0) << t.metric;
    EXPECT_EQ(t.p_value, 1.0) << t.metric;
    EXPECT_EQ(t.lower, 0.0);
    EXPECT_EQ(t.upper, 0.0);
  }
  EXPECT_EQ(pair.mcnemar.a_only, 0);
  EXPECT_EQ(pair.mcnemar.b_only, 0);
  EXPECT_EQ(pair.mcnemar.p_value, 1.0);
}

TEST(RunStatistics, McNemarCountsTheDiscordantQueriesByHand) {
  // 12 queries (queries 6 is a true negative, never right). A right on 0..5 and 7..9, B right on 0..1 only:
  // A-only = 2..5, 7..9 = 7 queries, B-only none; p = 2 / 2^7.
  const auto a = bootstrap_run(statistics_sample(
                                   "A", 12, [](std::size_t q) { return q <= 9; }, [](std::size_t) { return 0.5; }),
                               few_replicates(10));
  const auto b = bootstrap_run(statistics_sample(
                                   "B", 12, [](std::size_t q) { return q <= 1; }, [](std::size_t) { return 0.5; }),
                               few_replicates(10));
  const PairComparison pair = compare_runs(a, b);
  EXPECT_EQ(pair.mcnemar.a_only, 7);
  EXPECT_EQ(pair.mcnemar.b_only, 0);
  EXPECT_DOUBLE_EQ(pair.mcnemar.p_value, 2.0 / 128.0);
}

TEST(RunStatistics, AClearWinnerIsSignificantOnEveryResample) {
  const auto confidence = [](std::size_t q) { return 0.2 + 0.01 * static_cast<double>(q % 50); };
  const auto good = bootstrap_run(statistics_sample(
                                      "good", 70, [](std::size_t) { return true; }, confidence),
                                  few_replicates());
  const auto bad = bootstrap_run(statistics_sample(
                                     "bad", 70, [](std::size_t) { return false; }, confidence),
                                 few_replicates());
  const PairComparison pair = compare_runs(good, bad);
  for (const auto& t : pair.paired) {
    if (t.metric != "auc_pr" && t.metric != "recall_at_1") continue;
    // R@1 differs by 1; AUC-PR by less, since the true negatives' wrong answers interleave with the right ones.
    EXPECT_GT(t.difference, 0.5) << t.metric;
    EXPECT_EQ(t.p_value, 0.0) << t.metric;  // every replicate difference is positive
    EXPECT_GT(t.lower, 0.0) << t.metric;
  }
}

TEST(RunStatistics, RefusesToPairDifferentQueries) {
  const auto a = bootstrap_run(mixed_sample("A", 30, 0), few_replicates(10));
  const auto b = bootstrap_run(mixed_sample("B", 31, 0), few_replicates(10));
  EXPECT_EQ(testing::error_of([&] { compare_runs(a, b); }),
            "compare: A and B were not run on the same queries and ground truth");
}

TEST(RunStatistics, ADocumentGetsIntervalsPairsAndHolmAndNamesWhatItLeftOut) {
  testing::TempDir dir;
  results::ResultsDocument doc;
  for (const std::string name : {"A", "B", "C", "Old"}) {
    const RunSample s = mixed_sample(name, 35, name.size() + static_cast<std::size_t>(name[0]));
    results::RunRecord run;
    run.technique.name = name;
    run.dataset.name = "ds";
    run.dataset.queries = 35;
    run.dataset.refs = 35;
    run.protocol = "standard";
    MetricsOptions metrics;
    metrics.recall_at = s.recall_at;
    run.metrics = compute_metrics(s.rankings, s.ground_truth, s.num_refs, {}, metrics);
    run.per_query_csv = "per_query/ds/" + name + ".csv";
    fs::create_directories(dir.path() / "per_query" / "ds");
    auto rows = results::per_query_rows(s.rankings, s.ground_truth, 5);
    if (name == "Old")
      for (auto& row : rows) row.ground_truth_ranks.reset();  // as an older vprbench wrote it
    results::write_per_query_csv(dir.path() / run.per_query_csv, rows);
    doc.runs.push_back(run);
  }
  const auto notes = compute_statistics(doc, dir.path(), few_replicates(100));
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("Old on ds left out"), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("ground_truth_ranks"), std::string::npos) << notes[0];
  EXPECT_TRUE(doc.runs[3].intervals.empty());
  EXPECT_EQ(doc.runs[0].intervals.count("auc_pr"), 1u);
  ASSERT_TRUE(doc.statistics);
  const results::DatasetStatistics* s = doc.statistics->find("ds");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->mcnemar.size(), 3u);      // A-B, A-C, B-C
  EXPECT_EQ(s->paired.size(), 3u * 6u);  // x AUC-PR, R@1, R@5, EP, F1, mAP
  EXPECT_EQ(s->block_length, 4u);        // ceil(35^(1/3)) = ceil(3.27)
  for (const auto& t : s->paired) EXPECT_GE(t.p_holm, t.p_value) << t.a << " " << t.b << " " << t.metric;
  for (const auto& t : s->mcnemar) EXPECT_GE(t.p_holm, t.p_value);
  // find() flips a pair asked the other way round.
  const auto ab = s->find("A", "B", "auc_pr"), ba = s->find("B", "A", "auc_pr");
  ASSERT_TRUE(ab && ba);
  EXPECT_EQ(ab->difference, -ba->difference);
  EXPECT_EQ(ab->lower, -ba->upper);
}

TEST(RunStatistics, APerQueryCsvThatCannotServeIsNamed) {
  testing::TempDir dir;
  results::RunRecord run;
  run.technique.name = "A";
  run.dataset.name = "ds";
  run.dataset.queries = 3;
  run.protocol = "standard";
  run.per_query_csv = "per_query/ds/A.csv";
  const fs::path file = dir.path() / run.per_query_csv;
  EXPECT_EQ(testing::error_of([&] { sample_from_run(run, dir.path()); }),
            file.string() + ": not found (the per-query CSV of the run)");
  testing::write_text(
      file, "query,top1_ref,score,correct,ground_truth,top_refs,top_scores,ground_truth_ranks\n0,0,0.5,1,0,0,0.5,0\n");
  EXPECT_EQ(testing::error_of([&] { sample_from_run(run, dir.path()); }),
            file.string() + ": 1 rows, but the dataset has 3 queries");
}

}  // namespace
}  // namespace vprbench::analysis
