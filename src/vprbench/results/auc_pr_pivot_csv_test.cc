#include "vprbench/results/auc_pr_pivot_csv.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "vprbench/testing/test_support.h"

namespace vprbench::results {
namespace {

RunRecord run(const std::string& dataset, const std::string& technique, MetricValue auc_pr) {
  RunRecord r;
  r.dataset.name = dataset;
  r.technique.name = technique;
  r.metrics.auc_pr = auc_pr;
  return r;
}

TEST(AucPrPivotCsv, PivotOfAucPrWithEmptyCellsAndRoundTrip) {
  ResultsDocument doc;
  doc.runs = {run("a", "HOG", MetricValue::of(0.6546600000)), run("a", "CoHOG", MetricValue::undefined("x")),
              run("b", "CoHOG", MetricValue::of(0.25))};  // HOG was not run on b
  const AucPrPivot table = auc_pr_pivot_of(doc);
  testing::TempDir dir;
  write_auc_pr_pivot_csv(dir.path() / "summary_auc_pr.csv", table);
  std::ifstream in(dir.path() / "summary_auc_pr.csv");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "dataset,HOG,CoHOG\na,0.65466,\nb,,0.25\n");
  const AucPrPivot back = read_auc_pr_pivot_csv(dir.path() / "summary_auc_pr.csv");
  EXPECT_EQ(back.techniques, table.techniques);
  EXPECT_EQ(back.datasets, table.datasets);
  EXPECT_EQ(back.auc_pr, table.auc_pr);
}

}  // namespace
}  // namespace vprbench::results
