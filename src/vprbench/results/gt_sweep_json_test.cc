#include "vprbench/results/gt_sweep_json.h"

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vprbench/results/gt_sweep_csv.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::results {
namespace {

using testing::error_of;
using testing::TempDir;

GtSweepScores scores_of(double auc, double r1, double r5, std::optional<double> ep) {
  return {{MetricValue::of(auc), MetricValue::of(r1), MetricValue::of(r5),
           ep ? MetricValue::of(*ep) : MetricValue::undefined("no true negatives")}};
}

GtSweepDocument sample_document() {
  GtSweepDocument d;
  d.vprbench_version = "1.2.3";
  d.created_utc = "2026-12-16T09:00:00Z";
  d.command = "vprbench gt-sweep --dataset D";
  d.machine = {{"cpu", "test"}};
  d.protocol = "standard";
  d.dataset_name = "corridor";
  d.dataset_path = "/data/corridor";
  d.ground_truth_file = "/data/corridor/ground_truth.csv";
  d.num_queries = 3;
  d.num_refs = 3;
  d.centre = "diagonal";
  d.tolerances = {0, 2};
  d.swap = true;
  d.techniques = {{"HOG", "precomputed:/p/HOG"}, {"Net, \"VLAD\"", "precomputed:/p/NetVLAD"}};
  for (const char* name : {"original", "swapped"}) {
    GtSweepOrientation o{name, 3, 3, {}};
    for (const std::optional<int> k : {std::optional<int>(), std::optional<int>(0), std::optional<int>(2)}) {
      GtSweepLevel level;
      level.tolerance = k;
      level.gt_pairs = 3 + static_cast<std::size_t>(k.value_or(1));
      level.true_negatives = k ? 0 : 1;
      level.scores = {scores_of(0.1 + 0.1 * k.value_or(0), 1.0 / 3, 2.0 / 3, 0.25), scores_of(0.7, 0.5, 1, {})};
      level.stability.tau_b =
          k && *k == 2 ? MetricValue::undefined("every technique has the same AUC-PR") : MetricValue::of(-1.0 / 3);
      level.stability.top = {"Net, \"VLAD\""};
      level.stability.top_changed_vs_given = k && *k == 2;
      if (k && *k > 0) level.stability.top_changed_vs_previous = *k == 2;
      o.levels.push_back(std::move(level));
    }
    d.orientations.push_back(std::move(o));
  }
  return d;
}

void expect_same_value(const MetricValue& a, const MetricValue& b) {
  ASSERT_EQ(a.value.has_value(), b.value.has_value());
  if (a.value) {
    EXPECT_EQ(*a.value, *b.value);
  } else {
    EXPECT_EQ(a.undefined_reason, b.undefined_reason);
  }
}

TEST(GtSweepJson, RoundTripKeepsEveryField) {
  TempDir dir;
  const GtSweepDocument d = sample_document();
  write_gt_sweep_json(d, dir.path() / "gt_sweep.json");
  const GtSweepDocument r = read_gt_sweep_json(dir.path() / "gt_sweep.json");
  EXPECT_EQ(r.vprbench_version, d.vprbench_version);
  EXPECT_EQ(r.created_utc, d.created_utc);
  EXPECT_EQ(r.command, d.command);
  EXPECT_EQ(r.machine, d.machine);
  EXPECT_EQ(r.protocol, d.protocol);
  EXPECT_EQ(r.dataset_name, d.dataset_name);
  EXPECT_EQ(r.dataset_path, d.dataset_path);
  EXPECT_EQ(r.ground_truth_file, d.ground_truth_file);
  EXPECT_EQ(r.num_queries, 3u);
  EXPECT_EQ(r.num_refs, 3u);
  EXPECT_EQ(r.centre, "diagonal");
  EXPECT_EQ(r.tolerances, d.tolerances);
  EXPECT_TRUE(r.swap);
  ASSERT_EQ(r.techniques.size(), 2u);
  EXPECT_EQ(r.techniques[1].name, d.techniques[1].name);
  EXPECT_EQ(r.techniques[1].spec, d.techniques[1].spec);
  ASSERT_EQ(r.orientations.size(), 2u);
  for (std::size_t o = 0; o < 2; ++o) {
    EXPECT_EQ(r.orientations[o].name, d.orientations[o].name);
    ASSERT_EQ(r.orientations[o].levels.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& a = d.orientations[o].levels[i];
      const auto& b = r.orientations[o].levels[i];
      EXPECT_EQ(a.tolerance, b.tolerance);
      EXPECT_EQ(a.gt_pairs, b.gt_pairs);
      EXPECT_EQ(a.true_negatives, b.true_negatives);
      for (std::size_t t = 0; t < 2; ++t) {
        ASSERT_EQ(a.scores[t].values.size(), b.scores[t].values.size());
        for (std::size_t m = 0; m < a.scores[t].values.size(); ++m)
          expect_same_value(a.scores[t].values[m], b.scores[t].values[m]);
      }
      expect_same_value(a.stability.tau_b, b.stability.tau_b);
      EXPECT_EQ(a.stability.top, b.stability.top);
      EXPECT_EQ(a.stability.top_changed_vs_given, b.stability.top_changed_vs_given);
      EXPECT_EQ(a.stability.top_changed_vs_previous, b.stability.top_changed_vs_previous);
    }
  }
}

// Writes the sample, lets `edit` break it, and returns the reader's error.
template <class Edit>
std::string error_after(Edit edit) {
  TempDir dir;
  const auto file = dir.path() / "gt_sweep.json";
  write_gt_sweep_json(sample_document(), file);
  nlohmann::json j;
  std::ifstream(file) >> j;
  edit(j);
  testing::write_text(file, j.dump());
  std::string e = error_of([&] { read_gt_sweep_json(file); });
  const std::string prefix = file.string() + ": ";
  EXPECT_EQ(e.rfind(prefix, 0), 0u) << e;
  return e.substr(std::min(e.size(), prefix.size()));
}

TEST(GtSweepJson, StrictReaderNamesTheField) {
  EXPECT_EQ(error_after([](nlohmann::json& j) { j.erase("centre"); }), "top level: missing \"centre\"");
  EXPECT_EQ(error_after([](nlohmann::json& j) { j["centre"] = "middle"; }),
            "centre: \"middle\" is not \"diagonal\" or \"given\"");
  EXPECT_EQ(error_after([](nlohmann::json& j) { j["orientations"][0]["levels"][1]["techniques"][0]["auc_pr"] = "x"; }),
            "orientations[0].levels[1].techniques[0].auc_pr: expected a number or null");
  EXPECT_EQ(
      error_after([](nlohmann::json& j) { j["orientations"][0]["levels"][1]["techniques"][0]["auc_pr"] = nullptr; }),
      "orientations[0].levels[1].techniques[0].undefined.auc_pr: null needs its reason as a string here");
  EXPECT_EQ(error_after([](nlohmann::json& j) { j["orientations"][1]["levels"].erase(2); }),
            "orientations[1].levels: holds 2 levels for the given ground truth and 2 tolerances");
  EXPECT_EQ(error_after([](nlohmann::json& j) { j["orientations"][0]["levels"][2]["tolerance"] = 3; }),
            "orientations[0].levels[2].tolerance: expected 2");
  EXPECT_EQ(error_after([](nlohmann::json& j) { j["swap"] = false; }),
            "orientations: holds 2 entries; \"swap\": false means 1");
  EXPECT_EQ(error_after([](nlohmann::json& j) { j["orientations"][0]["levels"][0]["stability"]["top"][0] = "X"; }),
            "orientations[0].levels[0].stability.top[0]: \"X\" is not one of \"techniques\"");
  EXPECT_EQ(error_after([](nlohmann::json& j) { j["format"] = "vprbench-results"; }),
            "format: \"vprbench-results\" is not \"vprbench-gt-sweep\"");
}

TEST(GtSweepJson, MissingOrBrokenFileSaysSo) {
  TempDir dir;
  EXPECT_NE(error_of([&] { read_gt_sweep_json(dir.path() / "none.json"); }).find("cannot open"), std::string::npos);
  testing::write_text(dir.path() / "bad.json", "{");
  EXPECT_NE(error_of([&] { read_gt_sweep_json(dir.path() / "bad.json"); }).find("not valid JSON"), std::string::npos);
}

TEST(GtSweepCsv, TidyRowsRoundTrip) {
  TempDir dir;
  const GtSweepDocument d = sample_document();
  const auto file = dir.path() / "gt_sweep.csv";
  write_gt_sweep_csv(d, file);
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "orientation,tolerance,technique,auc_pr,recall_at_1,recall_at_5,extended_precision");
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "original,given,HOG,0.1,0.3333333333333333,0.6666666666666666,0.25");
  std::string second;
  std::getline(in, second);
  EXPECT_EQ(second, "original,given,\"Net, \"\"VLAD\"\"\",0.7,0.5,1,");  // EP undefined: an empty cell

  const auto rows = read_gt_sweep_csv(file);
  ASSERT_EQ(rows.size(), 2u * 3u * 2u);
  std::size_t i = 0;
  for (const auto& o : d.orientations)
    for (const auto& level : o.levels)
      for (std::size_t t = 0; t < 2; ++t, ++i) {
        EXPECT_EQ(rows[i].orientation, o.name);
        EXPECT_EQ(rows[i].tolerance, level.tolerance);
        EXPECT_EQ(rows[i].technique, d.techniques[t].name);
        ASSERT_EQ(rows[i].metrics, d.metrics);
        for (std::size_t m = 0; m < d.metrics.size(); ++m)
          EXPECT_EQ(rows[i].values.at(m), level.scores[t].values[m].value);
      }
}

TEST(GtSweepCsv, ReaderNamesTheLine) {
  TempDir dir;
  const auto file = dir.path() / "gt_sweep.csv";
  testing::write_text(file,
                      "orientation,tolerance,technique,auc_pr,recall_at_1,recall_at_5,extended_precision\n"
                      "original,-1,HOG,0.5,0.5,0.5,0.5\n");
  EXPECT_EQ(error_of([&] { read_gt_sweep_csv(file); }),
            file.string() + ": line 2: tolerance \"-1\" is not given or 0..1000000");
  testing::write_text(file, "orientation,tolerance,technique\n");
  EXPECT_EQ(error_of([&] { read_gt_sweep_csv(file); }),
            file.string() +
                ": line 1: 3 cells, expected at least 4 (orientation, tolerance, technique, then the metric keys)");
}

}  // namespace
}  // namespace vprbench::results
