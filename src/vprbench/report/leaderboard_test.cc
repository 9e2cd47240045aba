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

// One table per dataset now (techniques as rows, metrics as columns): the same hand-worked bests as when
// each metric had its own table, read as cells[technique][metric].
TEST(Leaderboard, HighestIsBestAndTiesAreAllBest) {
  const Leaderboard a = build_leaderboard(example(), "a", {metric("auc_pr")});
  EXPECT_EQ(a.dataset.name, "a");
  ASSERT_EQ(a.techniques, (std::vector<std::string>{"X", "Y", "Z"}));
  EXPECT_FALSE(a.cells[0][0].best);
  EXPECT_TRUE(a.cells[1][0].best);
  EXPECT_TRUE(a.cells[2][0].best);
  const Leaderboard b = build_leaderboard(example(), "b", {metric("auc_pr")});
  ASSERT_EQ(b.techniques, (std::vector<std::string>{"X", "Y", "Z"}));  // Z keeps its row, all missing
  EXPECT_FALSE(b.cells[0][0].best);                                    // missing is never best
  EXPECT_TRUE(b.cells[1][0].best);                                     // the only value is the best
  EXPECT_FALSE(b.cells[2][0].best);
  EXPECT_EQ(b.cells[2][0].value.undefined_reason, "not run on this dataset");
  EXPECT_EQ(b.cells[0][0].value.undefined_reason, "undefined: all queries wrong");
}

TEST(Leaderboard, LowestIsBestForTimes) {
  const Leaderboard a = build_leaderboard(example(), "a", {metric("encode_s")});
  EXPECT_FALSE(a.cells[0][0].best);
  EXPECT_TRUE(a.cells[1][0].best);
  EXPECT_FALSE(a.cells[2][0].best);
  const Leaderboard b = build_leaderboard(example(), "b", {metric("encode_s")});
  EXPECT_TRUE(b.cells[0][0].best);  // 0.5 = 0.5: tie
  EXPECT_TRUE(b.cells[1][0].best);
}

// Each column has its own best, by its own direction: Y is best on AUC-PR and t_e on dataset a, X on neither.
TEST(Leaderboard, EachColumnIsJudgedByItsOwnDirection) {
  const Leaderboard a = build_leaderboard(example(), "a");
  ASSERT_EQ(a.metrics.size(), results::leaderboard_columns().size());
  std::size_t auc = 0, te = 0;
  for (std::size_t m = 0; m < a.metrics.size(); ++m) {
    if (a.metrics[m].key == "auc_pr") auc = m;
    if (a.metrics[m].key == "encode_s") te = m;
  }
  EXPECT_TRUE(a.cells[1][auc].best);
  EXPECT_TRUE(a.cells[1][te].best);
  EXPECT_FALSE(a.cells[0][auc].best);
  EXPECT_FALSE(a.cells[0][te].best);
  EXPECT_TRUE(a.cells[2][auc].best);
  EXPECT_FALSE(a.cells[2][te].best);  // missing
}

TEST(Leaderboard, HtmlShowsBoldBestAndReasonsForMissing) {
  const std::string a = leaderboard_html(build_leaderboard(example(), "a", {metric("auc_pr")}), "lb-a");
  EXPECT_NE(
      a.find("<td class=\"best\" data-dataset=\"a\" data-technique=\"Y\" data-metric=\"auc_pr\"><b>0.900</b></td>"),
      std::string::npos)
      << a;
  EXPECT_NE(a.find("<td data-dataset=\"a\" data-technique=\"X\" data-metric=\"auc_pr\">0.800</td>"), std::string::npos);
  const std::string b = leaderboard_html(build_leaderboard(example(), "b", {metric("auc_pr")}), "lb-b");
  EXPECT_NE(b.find("title=\"not run on this dataset\">—</td>"), std::string::npos);
  EXPECT_NE(b.find("title=\"undefined: all queries wrong\">—</td>"), std::string::npos);
}

// The wide layout: one row per technique, one head per metric (with its description as tooltip), in a box
// that scrolls on its own when the page is narrow.
TEST(Leaderboard, HtmlIsOneWideTablePerDataset) {
  const std::string h = leaderboard_html(build_leaderboard(example(), "a"), "lb-a");
  EXPECT_EQ(h.rfind("<div class=\"tablebox\">", 0), 0u) << h;
  EXPECT_NE(h.find("id=\"lb-a\""), std::string::npos);
  std::size_t rows = 0, heads = 0;
  for (auto at = h.find("<th scope=\"row\">"); at != std::string::npos; at = h.find("<th scope=\"row\">", at + 1))
    ++rows;
  for (auto at = h.find("<th scope=\"col\" title="); at != std::string::npos;
       at = h.find("<th scope=\"col\" title=", at + 1))
    ++heads;
  EXPECT_EQ(rows, 3u);
  EXPECT_EQ(heads, results::leaderboard_columns().size());
  EXPECT_NE(h.find("title=\"Area under the precision-recall curve (higher is better).\"><span class=\"name\"><span "
                   "class=\"nobr\">AUC-PR</span></span>"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("><span class=\"name\">t_e</span><br><span class=\"sub\"><span class=\"dir\">↓</span> encoding time "
                   "(ms per query image)</span></th>"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("><span class=\"name\">RecallRate@<wbr>10</span><br><span class=\"sub\"><span "
                   "class=\"dir\">↑</span></span></th>"),
            std::string::npos)
      << h;
  EXPECT_EQ(h.find("data-dataset=\"b\""), std::string::npos);
}

TEST(Leaderboard, TimesShowInMilliseconds) {
  const std::string a = leaderboard_html(build_leaderboard(example(), "a", {metric("encode_s")}), "lb-a");
  EXPECT_NE(a.find(">10.0</b>"), std::string::npos) << a;  // 0.010 s
  const std::string b = leaderboard_html(build_leaderboard(example(), "b", {metric("encode_s")}), "lb-b");
  EXPECT_NE(b.find(">500</b>"), std::string::npos) << b;  // 0.5 s
}

TEST(Leaderboard, HasTheMetricsTheIssueAsksFor) {
  std::vector<std::string> ids;
  for (const auto& m : results::leaderboard_columns()) ids.push_back(m.key);
  EXPECT_EQ(ids, (std::vector<std::string>{"auc_pr", "recall_at_1", "recall_at_5", "recall_at_10", "extended_precision",
                                           "auc_roc", "encode_s", "match_s", "descriptor_bytes"}));
}

}  // namespace
}  // namespace vprbench::report

namespace vprbench::report {
namespace {

// Dataset "s": X 0.9, Y 0.7, Z 0.5 on AUC-PR; `p` is the paired test of X against Y.
results::ResultsDocument significance_example(double p) {
  results::ResultsDocument d;
  for (const auto& [name, auc] : std::vector<std::pair<std::string, double>>{{"X", 0.9}, {"Y", 0.7}, {"Z", 0.5}}) {
    RunRecord r;
    r.dataset.name.assign(1, 's');  // not = "s": GCC 12 gives a false -Wstringop-overflow on it here
    r.technique.name = name;
    r.metrics.auc_pr = MetricValue::of(auc);
    r.intervals["auc_pr"] = {auc - 0.1, auc + 0.05, 1000};
    d.runs.push_back(r);
  }
  results::StatisticsRecord statistics;
  results::DatasetStatistics s;
  s.dataset = "s";
  // Stored the other way round: the leaderboard must find it either way.
  s.paired.push_back({"Y", "X", "auc_pr", -0.2, -0.3, -0.1, p, p, 1000});
  s.paired.push_back({"X", "Z", "auc_pr", 0.4, 0.3, 0.5, 0.001, 0.002, 1000});
  statistics.datasets.push_back(s);
  d.statistics = statistics;
  return d;
}

TEST(Leaderboard, TheBestIsSignificantOnlyBelowFivePercentAgainstTheRunnerUp) {
  const Leaderboard clear = build_leaderboard(significance_example(0.01), "s", {metric("auc_pr")});
  EXPECT_TRUE(clear.cells[0][0].best);
  EXPECT_TRUE(clear.cells[0][0].significant);
  EXPECT_EQ(clear.cells[0][0].runner_up, "Y");  // not Z, though the X-Z test is there too
  const std::string clear_html = leaderboard_html(clear, "t");
  EXPECT_NE(clear_html.find("<td class=\"best\""), std::string::npos);
  EXPECT_NE(clear_html.find("<b>0.900</b><br><span class=\"ci\">0.800–0.950</span>"), std::string::npos) << clear_html;

  const Leaderboard unclear = build_leaderboard(significance_example(0.3), "s", {metric("auc_pr")});
  EXPECT_TRUE(unclear.cells[0][0].best);
  EXPECT_FALSE(unclear.cells[0][0].significant);
  const std::string html = leaderboard_html(unclear, "t");
  EXPECT_EQ(html.find("<b>"), std::string::npos) << html;  // nothing bold
  EXPECT_NE(html.find("class=\"best-ns\""), std::string::npos);
  EXPECT_NE(html.find("not significantly better than Y (paired bootstrap p = 0.300)"), std::string::npos);
  // Exactly at 0.05 is not below it.
  EXPECT_FALSE(build_leaderboard(significance_example(0.05), "s", {metric("auc_pr")}).cells[0][0].significant);
}

TEST(Leaderboard, TiesAndUntestedColumnsKeepThePlainMark) {
  results::ResultsDocument tie = significance_example(0.9);
  tie.runs[1].metrics.auc_pr = MetricValue::of(0.9);  // Y ties X
  const Leaderboard board = build_leaderboard(tie, "s", {metric("auc_pr"), metric("encode_s")});
  EXPECT_TRUE(board.cells[0][0].best && board.cells[0][0].significant);
  EXPECT_TRUE(board.cells[1][0].best && board.cells[1][0].significant);
  EXPECT_TRUE(board.cells[0][0].runner_up.empty());
}

}  // namespace
}  // namespace vprbench::report
