// metrics_to_json / curves_to_json: key names of docs/results-format.md, null + reason for undefined.
#include "vprbench/metrics/metrics_json.h"

#include <limits>

#include <gtest/gtest.h>

namespace vprbench {
namespace {

Metrics sample() {
  Metrics m;
  m.auc_pr = MetricValue::of(0.69);
  m.auc_roc = MetricValue::undefined("no true negatives in the ground truth");
  m.accuracy = MetricValue::of(0.47);
  m.recall_at_n[1] = MetricValue::of(0.47);
  m.recall_at_n[25] = MetricValue::undefined("N = 25 is more than the 20 references in the map");
  m.recall_at_100_precision = MetricValue::of(0.1);
  m.recall_at_95_precision = MetricValue::of(0.2);
  m.extended_precision = MetricValue::of(0.55);
  m.f1_max = MetricValue::of(0.6);
  m.map = MetricValue::of(std::numeric_limits<double>::quiet_NaN());  // a value that JSON cannot hold
  m.rmf = MetricValue::of(20);
  m.tmf = MetricValue::of(53);
  // pcu left default: never computed
  m.pr = {{1, 0.5, 0}, {0.5, 1, 1}, {0.1, -std::numeric_limits<double>::infinity()}};
  m.tp_gaps = {1, 1, 3};
  m.tp_gap_histogram = {{1, 2}, {3, 1}};
  return m;
}

TEST(MetricsJson, ValuesNullsAndReasons) {
  const auto j = metrics_to_json(sample());
  EXPECT_DOUBLE_EQ(j.at("auc_pr").get<double>(), 0.69);
  EXPECT_TRUE(j.at("auc_roc").is_null());
  EXPECT_EQ(j.at("undefined").at("auc_roc"), "no true negatives in the ground truth");
  EXPECT_DOUBLE_EQ(j.at("recall_at_n").at("1").get<double>(), 0.47);
  EXPECT_TRUE(j.at("recall_at_n").at("25").is_null());
  EXPECT_NE(j.at("undefined").at("recall_at_n.25").get<std::string>().find("more than"), std::string::npos);
  for (const char* key : {"accuracy", "recall_at_100_precision", "recall_at_95_precision", "extended_precision",
                          "f1_max", "rmf", "tmf"})
    EXPECT_TRUE(j.at(key).is_number()) << key;
  EXPECT_TRUE(j.at("map").is_null());
  EXPECT_TRUE(j.at("undefined").contains("map"));
  EXPECT_TRUE(j.at("pcu").is_null());
  EXPECT_TRUE(j.at("undefined").contains("pcu"));
}

TEST(MetricsJson, NoUndefinedObjectWhenEverythingIsDefined) {
  Metrics m;
  for (MetricValue* v : {&m.auc_pr, &m.auc_roc, &m.accuracy, &m.recall_at_100_precision, &m.recall_at_95_precision,
                         &m.extended_precision, &m.f1_max, &m.map, &m.pcu, &m.rmf, &m.tmf})
    *v = MetricValue::of(0.5);
  EXPECT_FALSE(metrics_to_json(m).contains("undefined"));
}

TEST(CurvesJson, KeysAndAbsentRoc) {
  const auto j = curves_to_json(sample());
  EXPECT_EQ(j.at("pr").at("recall").size(), 3u);
  EXPECT_EQ(j.at("pr").at("precision").size(), 3u);
  EXPECT_EQ(j.at("pr").at("thresholds").size(), 2u);
  EXPECT_TRUE(j.at("pr").at("thresholds").at(1).is_null());  // -inf
  EXPECT_FALSE(j.contains("roc"));
  EXPECT_EQ(j.at("tp_gaps").at("gaps"), nlohmann::json({1, 1, 3}));
  EXPECT_EQ(j.at("tp_gaps").at("histogram").at("1"), 2);
  EXPECT_EQ(j.at("tp_gaps").at("histogram").at("3"), 1);

  Metrics with_roc = sample();
  with_roc.roc = {{0, 1}, {0, 1}, {2, 1}};
  const auto r = curves_to_json(with_roc);
  EXPECT_EQ(r.at("roc").at("fpr"), nlohmann::json({0.0, 1.0}));
  EXPECT_EQ(r.at("roc").at("tpr"), nlohmann::json({0.0, 1.0}));
  EXPECT_EQ(r.at("roc").at("thresholds"), nlohmann::json({2.0, 1.0}));
}

}  // namespace
}  // namespace vprbench
