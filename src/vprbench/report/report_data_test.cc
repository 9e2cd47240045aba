#include "vprbench/report/report_data.h"

#include <fstream>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::report {
namespace {

using nlohmann::json;

json minimal_run(const std::string& dataset, const std::string& technique) {
  return {{"dataset", {{"name", dataset}, {"path", "/d/" + dataset}, {"queries", 3}, {"refs", 4}, {"true_negatives", 1}}},
          {"technique", {{"name", technique}, {"spec", "precomputed:/x/" + technique}}},
          {"protocol", "standard"},
          {"metrics",
           {{"auc_pr", 0.5},
            {"auc_roc", nullptr},
            {"recall_at_n", {{"1", 0.25}, {"5", nullptr}}},
            {"undefined", {{"auc_roc", "no true negatives in the ground truth"}, {"recall_at_n", {{"5", "R < N"}}}}}}},
          {"timing", {{"encode_s_per_image", 0.01}, {"match_s_per_pair", nullptr}, {"source", "precomputed file"}}},
          {"curves",
           {{"pr", {{"recall", {0.0, 1.0}}, {"precision", {1.0, 0.5}}, {"thresholds", {0.9}}}},
            {"tp_gaps", {{"gaps", {1, 1, 3}}, {"histogram", {{"1", 2}, {"3", 1}}}}}}},
          {"per_query_csv", "per_query/" + dataset + "/" + technique + ".csv"}};
}

json document(std::vector<json> runs) {
  return {{"vprbench_version", "0.1.0"}, {"protocol", "standard"}, {"machine", {{"cores", 2}}}, {"runs", runs}};
}

TEST(ReportData, ReadsValuesAndReasons) {
  const ReportData d = parse_report_data(document({minimal_run("a", "HOG"), minimal_run("b", "HOG"),
                                                   minimal_run("a", "CALC")}),
                                         "results.json");
  EXPECT_EQ(d.datasets(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(d.techniques(), (std::vector<std::string>{"HOG", "CALC"}));
  ASSERT_NE(d.find("a", "CALC"), nullptr);
  EXPECT_EQ(d.find("b", "CALC"), nullptr);
  const RunData& r = *d.find("a", "HOG");
  EXPECT_EQ(r.queries, 3u);
  EXPECT_EQ(r.refs, 4u);
  EXPECT_EQ(r.true_negatives, 1u);
  EXPECT_DOUBLE_EQ(*r.metric("auc_pr").value, 0.5);
  EXPECT_FALSE(r.metric("auc_roc").value);
  EXPECT_EQ(r.metric("auc_roc").reason, "no true negatives in the ground truth");
  EXPECT_FALSE(r.metric("extended_precision").value);
  EXPECT_FALSE(r.metric("extended_precision").reason.empty());
  EXPECT_DOUBLE_EQ(*r.recall_at_n.at(1).value, 0.25);
  EXPECT_EQ(r.recall_at_n.at(5).reason, "R < N");
  EXPECT_DOUBLE_EQ(*r.encode_s.value, 0.01);
  EXPECT_FALSE(r.match_s.value);
  EXPECT_NE(r.match_s.reason.find("precomputed file"), std::string::npos);
  EXPECT_FALSE(r.descriptor_bytes.value);  // no "descriptor" object
  EXPECT_EQ(r.pr.x, (std::vector<double>{0.0, 1.0}));
  EXPECT_FALSE(r.roc.has_value());
  EXPECT_EQ(r.tp_gap_histogram, (std::map<int, int>{{1, 2}, {3, 1}}));
}

void expect_error(const json& doc, const std::string& fragment) {
  try {
    parse_report_data(doc, "/out/results.json");
    FAIL() << "no error for " << fragment;
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/out/results.json"), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

TEST(ReportData, BadDocumentsNameTheFileAndThePlace) {
  expect_error(json::array(), "expected a JSON object");
  expect_error(json{{"protocol", "standard"}}, "missing \"runs\"");
  auto run = minimal_run("a", "HOG");
  run["metrics"]["auc_pr"] = "high";
  expect_error(document({run}), "runs[0].metrics.auc_pr");
  run = minimal_run("a", "HOG");
  run["curves"]["pr"]["precision"] = {1.0};
  expect_error(document({run}), "differ in length");
  run = minimal_run("a", "HOG");
  run.erase("technique");
  expect_error(document({run}), "missing \"technique\"");
  expect_error(document({minimal_run("a", "HOG"), minimal_run("a", "HOG")}), "appears twice");
  run = minimal_run("a", "HOG");
  run["metrics"]["recall_at_n"] = {{"zero", 1.0}};
  expect_error(document({run}), "recall_at_n");
}

TEST(ReportData, FileErrorsNameTheFile) {
  testing::TempDir dir;
  try {
    load_report_data(dir.path() / "results.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find((dir.path() / "results.json").string()), std::string::npos);
  }
  std::ofstream(dir.path() / "broken.json") << "{\"runs\": [";
  try {
    load_report_data(dir.path() / "broken.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
}

}  // namespace
}  // namespace vprbench::report
