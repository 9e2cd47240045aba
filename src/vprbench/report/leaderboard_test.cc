#include "vprbench/report/leaderboard.h"

#include <gtest/gtest.h>

namespace vprbench::report {
namespace {

using results::ResultsDocument;
using results::RunRecord;

RunRecord run(const std::string& dataset, const std::string& technique, std::optional<double> auc,
              std::optional<double> te) {
  RunRecord r;
  r.dataset.name = dataset;
  r.technique.name = technique;
  r.metrics.auc_pr = auc ? MetricValue::of(*auc) : MetricValue::undefined("undefined: all queries wrong");
  r.timing.encode_s_per_image = te;
  return r;
}

const results::MetricColumn& metric(const std::string& id) {
  for (const auto& m : results::leaderboard_columns())
    if (m.key == id) return m;
  throw std::runtime_error("no metric " + id);
}

// Hand-worked: dataset a has a tie at the top and a missing value; dataset b lacks technique Z entirely.
ResultsDocument example() {
  ResultsDocument d;
  d.runs = {run("a", "X", 0.8, 0.020), run("a", "Y", 0.9, 0.010), run("a", "Z", 0.9, std::nullopt),
            run("b", "X", std::nullopt, 0.5), run("b", "Y", 0.1, 0.5)};
  return d;
}

TEST(Leaderboard, HighestIsBestAndTiesAreAllBest) {
  const Leaderboard b = build_leaderboard(example(), metric("auc_pr"));
  ASSERT_EQ(b.datasets, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(b.techniques, (std::vector<std::string>{"X", "Y", "Z"}));
  EXPECT_FALSE(b.cells[0][0].best);
  EXPECT_TRUE(b.cells[0][1].best);
  EXPECT_TRUE(b.cells[0][2].best);
  EXPECT_FALSE(b.cells[1][0].best);  // missing is never best
  EXPECT_TRUE(b.cells[1][1].best);   // the only value is the best
  EXPECT_FALSE(b.cells[1][2].best);
  EXPECT_EQ(b.cells[1][2].value.undefined_reason, "not run on this dataset");
  EXPECT_EQ(b.cells[1][0].value.undefined_reason, "undefined: all queries wrong");
}

TEST(Leaderboard, LowestIsBestForTimes) {
  const Leaderboard b = build_leaderboard(example(), metric("encode_s"));
  EXPECT_FALSE(b.cells[0][0].best);
  EXPECT_TRUE(b.cells[0][1].best);
  EXPECT_FALSE(b.cells[0][2].best);
  EXPECT_TRUE(b.cells[1][0].best);  // 0.5 = 0.5: tie
  EXPECT_TRUE(b.cells[1][1].best);
}

TEST(Leaderboard, HtmlShowsBoldBestAndReasonsForMissing) {
  const std::string h = leaderboard_html(build_leaderboard(example(), metric("auc_pr")));
  EXPECT_NE(
      h.find("<td class=\"best\" data-dataset=\"a\" data-technique=\"Y\" data-metric=\"auc_pr\"><b>0.900</b></td>"),
      std::string::npos)
      << h;
  EXPECT_NE(h.find("<td data-dataset=\"a\" data-technique=\"X\" data-metric=\"auc_pr\">0.800</td>"), std::string::npos);
  EXPECT_NE(h.find("title=\"not run on this dataset\">—</td>"), std::string::npos);
  EXPECT_NE(h.find("title=\"undefined: all queries wrong\">—</td>"), std::string::npos);
}

TEST(Leaderboard, TimesShowInMilliseconds) {
  const std::string h = leaderboard_html(build_leaderboard(example(), metric("encode_s")));
  EXPECT_NE(h.find(">10.0</b>"), std::string::npos) << h;  // 0.010 s
  EXPECT_NE(h.find(">500</b>"), std::string::npos) << h;   // 0.5 s
}

TEST(Leaderboard, HasTheMetricsTheIssueAsksFor) {
  std::vector<std::string> ids;
  for (const auto& m : results::leaderboard_columns()) ids.push_back(m.key);
  EXPECT_EQ(ids, (std::vector<std::string>{"auc_pr", "recall_at_1", "recall_at_5", "recall_at_10", "extended_precision",
                                           "auc_roc", "encode_s", "match_s", "descriptor_bytes"}));
}

}  // namespace
}  // namespace vprbench::report
