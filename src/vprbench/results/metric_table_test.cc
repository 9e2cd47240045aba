#include "vprbench/results/metric_table.h"

#include <set>

#include <gtest/gtest.h>

namespace vprbench::results {
namespace {

TEST(MetricTable, KeysAreUniqueAndIdsFindTheirRow) {
  std::set<std::string> keys;
  for (int id = 0; id <= static_cast<int>(MetricId::kDescriptorBytes); ++id) {
    const MetricColumn& c = metric_column(static_cast<MetricId>(id));
    EXPECT_TRUE(keys.insert(c.key).second) << c.key;
    EXPECT_FALSE(c.label.empty()) << c.key;
    EXPECT_TRUE(c.get) << c.key;
  }
  EXPECT_EQ(metric_column(MetricId::kAucPr).label, "AUC-PR");
  EXPECT_EQ(metric_column(MetricId::kTmf).label, "TMF");
  EXPECT_EQ(metric_column(MetricId::kDescriptorBytes).direction, Direction::kLowerIsBetter);
  EXPECT_EQ(stored_metrics().size(), 11u);  // every Metrics value of results.json's "metrics" object
}

TEST(MetricTable, StoredMetricsReadTheirField) {
  RunRecord r;
  r.metrics.f1_max = MetricValue::of(0.75);
  EXPECT_EQ(*metric_column(MetricId::kF1Max).get(r).value, 0.75);
  r.metrics.recall_at_n[5] = MetricValue::of(0.5);
  EXPECT_EQ(*recall_at_column(5).get(r).value, 0.5);
  EXPECT_FALSE(recall_at_column(7).get(r).value);
  EXPECT_EQ(recall_at_column(7).label, "RecallRate@7");
}

TEST(MetricTable, DerivedColumnsSayWhyAValueIsMissing) {
  RunRecord r;
  r.timing.source = "precomputed file";
  EXPECT_EQ(metric_column(MetricId::kEncodeTime).get(r).undefined_reason, "not measured (precomputed file)");
  r.timing.encode_s_per_image = 0.002;
  EXPECT_EQ(*metric_column(MetricId::kEncodeTime).get(r).value, 0.002);
  EXPECT_EQ(metric_column(MetricId::kDescriptorBytes).get(r).undefined_reason,
            "descriptor size unknown (precomputed data)");
}

}  // namespace
}  // namespace vprbench::results
