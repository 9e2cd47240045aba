// The sweep's figures come from a run record through the metric table: a hand-built record gives them back,
// and a missing run is one clear error.
#include "vprbench/analysis/sweep.h"

#include <gtest/gtest.h>

#include "vprbench/pipeline/sweep_console.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::analysis {
namespace {

results::RunRecord hand_run(const std::string& name, double auc, double r1, std::size_t bytes) {
  results::RunRecord r;
  r.dataset.name = "d";
  r.technique = {name, "hog:cell=8"};
  r.metrics.auc_pr = MetricValue::of(auc);
  r.metrics.recall_at_n[1] = MetricValue::of(r1);
  r.metrics.recall_at_n[5] = MetricValue::of(1.0);
  r.timing.encode_s_per_image = 0.25;
  r.timing.match_s_per_pair = 2e-6;
  r.descriptor = DescriptorInfo{bytes / 4, bytes, "float32", ""};
  return r;
}

TEST(SweepPoints, ReadsEachFigureFromTheRun) {
  results::ResultsDocument doc;
  doc.runs = {hand_run("hog cell=8", 0.5, 0.75, 400), hand_run("hog cell=16", 0.25, 0.5, 100)};
  doc.runs[1].descriptor.reset();  // unknown size
  doc.runs[1].metrics.auc_pr = MetricValue::undefined("no positives");
  const auto points =
      sweep_points(doc, "d", {{{"16"}, "hog cell=16"}, {{"8"}, "hog cell=8"}}, "r.json",
                   {results::MetricRef::of(results::MetricId::kAucPr), results::MetricRef::recall_at(1)});
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].run, "hog cell=16");
  EXPECT_FALSE(points[0].metrics.at(0).has_value());
  EXPECT_EQ(points[0].metrics.at(1), 0.5);
  EXPECT_FALSE(points[0].bytes.has_value());
  EXPECT_EQ(points[1].values, std::vector<std::string>{"8"});
  EXPECT_EQ(points[1].metrics.at(0), 0.5);
  EXPECT_EQ(points[1].metrics.at(1), 0.75);
  EXPECT_EQ(points[1].bytes, 400u);
  EXPECT_EQ(points[1].dims, 100u);
  EXPECT_EQ(points[1].dtype, "float32");
  EXPECT_EQ(points[1].encode_s, 0.25);
  EXPECT_EQ(points[1].match_s, 2e-6);
  EXPECT_EQ(testing::error_of([&] {
              sweep_points(doc, "d", {{{"32"}, "hog cell=32"}}, "r.json", results::SweepDocument{}.metrics);
            }),
            "r.json: no run of 'hog cell=32' on 'd'");
}

TEST(SweepPoints, ConsoleTableHasOneRowPerValue) {
  results::ResultsDocument doc;
  doc.runs = {hand_run("hog cell=8", 0.5, 0.75, 400)};
  results::SweepDocument sweep;
  sweep.dataset = "d";
  sweep.technique = "hog";
  sweep.protocol = "standard";
  sweep.parameters = {"cell"};
  sweep.points = sweep_points(doc, "d", {{{"8"}, "hog cell=8"}}, "r.json", sweep.metrics);
  EXPECT_EQ(pipeline::sweep_table(sweep),
            "sweep of cell of hog on d (protocol standard):\n"
            "  cell  AUC-PR  R@1    bytes  t_e (ms)  t_m (ms)\n"
            "  8     0.500   0.750  400    250       0.002\n");
}

}  // namespace
}  // namespace vprbench::analysis
