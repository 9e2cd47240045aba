// The statistics parts of results.json: they round-trip through results.json exactly (NaN as null), and a bad
// field gets one line naming the file and its JSON path.
#include "vprbench/results/statistics_json.h"

#include <cmath>

#include <gtest/gtest.h>

#include "vprbench/results/results_json.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::results {
namespace {

ResultsDocument statistics_document() {
  ResultsDocument doc;
  RunRecord run;
  run.dataset.name = "corridor";
  run.technique.name = "HOG";
  run.protocol = "standard";
  run.intervals["auc_pr"] = {0.25, 0.5, 1000};
  run.intervals["map"] = {std::nan(""), std::nan(""), 0};
  doc.runs.push_back(run);
  StatisticsRecord s;
  s.seed = 18446744073709551615ull;  // the largest seed survives JSON
  s.block_length_rule = "fixed: 3";
  DatasetStatistics d;
  d.dataset = "corridor";
  d.queries = 111;
  d.block_length = 3;
  d.paired.push_back({"HOG", "CoHOG", "auc_pr", -0.125, -0.25, 0.0625, 0.04, 0.12, 998});
  d.mcnemar.push_back({"HOG", "CoHOG", 4, 9, 0.267, 0.8});
  s.datasets.push_back(d);
  doc.statistics = s;
  return doc;
}

TEST(StatisticsJson, RoundTripsThroughResultsJson) {
  testing::TempDir dir;
  write_results_json(dir.path() / "results.json", statistics_document());
  const ResultsDocument back = read_results_json(dir.path() / "results.json");
  ASSERT_EQ(back.runs.size(), 1u);
  EXPECT_EQ(back.runs[0].intervals.at("auc_pr").lower, 0.25);
  EXPECT_EQ(back.runs[0].intervals.at("auc_pr").replicates, 1000u);
  EXPECT_TRUE(std::isnan(back.runs[0].intervals.at("map").upper));
  ASSERT_TRUE(back.statistics);
  EXPECT_EQ(back.statistics->seed, 18446744073709551615ull);
  EXPECT_EQ(back.statistics->block_length_rule, "fixed: 3");
  const DatasetStatistics* d = back.statistics->find("corridor");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->block_length, 3u);
  ASSERT_EQ(d->paired.size(), 1u);
  EXPECT_EQ(d->paired[0].difference, -0.125);
  EXPECT_EQ(d->paired[0].p_holm, 0.12);
  EXPECT_EQ(d->paired[0].replicates, 998u);
  ASSERT_EQ(d->mcnemar.size(), 1u);
  EXPECT_EQ(d->mcnemar[0].b_only, 9);
}

TEST(StatisticsJson, ABadFieldIsNamedWithItsPath) {
  nlohmann::json j = statistics_to_json(*statistics_document().statistics);
  j["datasets"][0]["paired"][0]["p_value"] = 1.5;
  EXPECT_EQ(testing::error_of([&] { statistics_from_json(j, "r.json", "statistics"); }),
            "r.json: statistics.datasets[0].paired[0].p_value: expected a p-value in [0, 1]");
  j = statistics_to_json(*statistics_document().statistics);
  j["datasets"][0].erase("mcnemar");
  EXPECT_EQ(testing::error_of([&] { statistics_from_json(j, "r.json", "statistics"); }),
            "r.json: statistics.datasets[0]: missing \"mcnemar\"");
  nlohmann::json intervals = intervals_to_json(statistics_document().runs[0].intervals);
  intervals["auc_pr"]["lower"] = 0.75;
  EXPECT_EQ(testing::error_of([&] { intervals_from_json(intervals, "r.json", "runs[0].intervals"); }),
            "r.json: runs[0].intervals.auc_pr: lower is above upper");
}

}  // namespace
}  // namespace vprbench::results
