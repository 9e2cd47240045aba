#include "vprbench/results/summary_csv.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "vprbench/testing/test_support.h"

namespace vprbench::results {
namespace {

RunRecord run(const std::string& dataset, const std::string& technique, double auc_pr) {
  RunRecord r;
  r.dataset.name = dataset;
  r.technique.name = technique;
  r.protocol = "standard";
  r.metrics.auc_pr = MetricValue::of(auc_pr);
  r.metrics.recall_at_n = {{1, MetricValue::of(0.5)}, {10, MetricValue::undefined("R < N")}};
  r.timing.encode_s_per_image = 0.25;
  return r;
}

TEST(SummaryCsv, OneRowPerRunEveryScalarMetricAColumn) {
  ResultsDocument doc;
  doc.runs = {run("a", "HOG", 0.65), run("b, with comma", "Co\"HOG", 0.25)};
  doc.runs[1].metrics.recall_at_n[2] = MetricValue::of(0.75);
  const Summary summary = summary_of(doc);
  testing::TempDir dir;
  write_summary_csv(dir.path() / "summary.csv", summary);
  std::ifstream in(dir.path() / "summary.csv");
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(header,
            "dataset,technique,protocol,auc_pr,auc_roc,accuracy,recall_at_100_precision,recall_at_95_precision,"
            "extended_precision,f1_max,map,pcu,rmf,tmf,recall_at_1,recall_at_2,recall_at_10,encode_s,match_s,"
            "descriptor_bytes");
  EXPECT_EQ(first, "a,HOG,standard,0.65000000000000002,,,,,,,,,,,0.5,,,0.25,,");
  EXPECT_EQ(second.rfind("\"b, with comma\",\"Co\"\"HOG\",standard,", 0), 0u) << second;

  const Summary back = read_summary_csv(dir.path() / "summary.csv");
  EXPECT_EQ(back.value_columns, summary.value_columns);
  ASSERT_EQ(back.rows.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.rows[i].dataset, summary.rows[i].dataset);
    EXPECT_EQ(back.rows[i].technique, summary.rows[i].technique);
    EXPECT_EQ(back.rows[i].protocol, summary.rows[i].protocol);
    EXPECT_EQ(back.rows[i].values, summary.rows[i].values);
  }
}

TEST(SummaryCsv, IntervalsFollowAsLowerAndUpperColumns) {
  ResultsDocument doc;
  doc.runs = {run("a", "HOG", 0.65), run("a", "CoHOG", 0.25)};
  doc.runs[0].intervals["auc_pr"] = {0.5, 0.75, 1000};
  doc.runs[0].intervals["recall_at_1"] = {0.25, 0.625, 1000};
  doc.runs[1].intervals["auc_pr"] = {std::nan(""), std::nan(""), 0};  // no finite replicate
  const Summary summary = summary_of(doc);
  const std::vector<std::string> tail(summary.value_columns.end() - 4, summary.value_columns.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"auc_pr_lower", "auc_pr_upper", "recall_at_1_lower", "recall_at_1_upper"}));
  EXPECT_EQ(summary.rows[0].values.at("auc_pr_lower"), 0.5);
  EXPECT_EQ(summary.rows[0].values.at("recall_at_1_upper"), 0.625);
  EXPECT_FALSE(summary.rows[1].values.at("auc_pr_lower").has_value());
  EXPECT_FALSE(summary.rows[1].values.at("recall_at_1_lower").has_value());
  testing::TempDir dir;
  write_summary_csv(dir.path() / "summary.csv", summary);
  EXPECT_EQ(read_summary_csv(dir.path() / "summary.csv").rows[0].values, summary.rows[0].values);
}

}  // namespace
}  // namespace vprbench::results
