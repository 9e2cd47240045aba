#include "vprbench/report/gt_sweep_section.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "vprbench/report/html_report.h"
#include "vprbench/results/gt_sweep_json.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::report {
namespace {

using testing::TempDir;

// Two techniques over the given ground truth and k = 0, 1; B leads at k = 1; the swapped orientation has one
// undefined AUC-PR.
results::GtSweepDocument gt_sweep_sample() {
  results::GtSweepDocument d;
  d.vprbench_version = "0.1.0";
  d.created_utc = "2026-12-16T09:00:00Z";
  d.command = "vprbench gt-sweep";
  d.protocol = "standard";
  d.dataset_name = "route";
  d.dataset_path = "/data/route";
  d.ground_truth_file = "/data/route/ground_truth.csv";
  d.num_queries = d.num_refs = 4;
  d.centre = "diagonal";
  d.tolerances = {0, 1};
  d.swap = true;
  d.techniques = {{"A<1>", "precomputed:/a"}, {"B", "precomputed:/b"}};
  const double auc[2][3][2] = {{{0.8, 0.4}, {0.3, 0.2}, {0.5, 0.6}}, {{0.7, 0.1}, {0.2, 0.25}, {0.4, 0.3}}};
  for (int o = 0; o < 2; ++o) {
    results::GtSweepOrientation orientation{o ? "swapped" : "original", 4, 4, {}};
    for (int i = 0; i < 3; ++i) {
      results::GtSweepLevel level;
      if (i) level.tolerance = i - 1;
      for (int t = 0; t < 2; ++t) {
        results::GtSweepScores s;
        // AUC-PR, R@1, R@5, EP: the document's default metrics.
        s.values = {o == 1 && i == 2 && t == 1 ? MetricValue::undefined("no positives") : MetricValue::of(auc[o][i][t]),
                    MetricValue::of(0.5), MetricValue::of(0.75), MetricValue::of(0.25)};
        level.scores.push_back(s);
      }
      level.stability.tau_b =
          i == 1 ? MetricValue::undefined("every technique has the same AUC-PR at tolerance 0") : MetricValue::of(1);
      level.stability.top = {i == 2 && o == 0 ? "B" : "A<1>"};
      level.stability.top_changed_vs_given = i == 2 && o == 0;
      if (i > 1) level.stability.top_changed_vs_previous = i == 2 && o == 0;
      orientation.levels.push_back(std::move(level));
    }
    d.orientations.push_back(std::move(orientation));
  }
  return d;
}

TEST(GtSweepSection, TablesFigureAndProvenance) {
  TempDir dir;
  const PageSection s = build_gt_sweep_section(gt_sweep_sample(), dir.path());
  EXPECT_NE(s.nav_html.find("#gt-sweep"), std::string::npos);
  const std::string& h = s.body_html;
  EXPECT_NE(h.find("<h2 id=\"gt-sweep\">"), std::string::npos);
  EXPECT_NE(h.find("A&lt;1&gt;"), std::string::npos);  // names escaped
  EXPECT_EQ(h.find("A<1>"), std::string::npos);
  // Original: A best as given (0.800), B best at k = 1 (0.600).
  EXPECT_NE(h.find("<td class=\"best\"><b>0.800</b></td>"), std::string::npos);
  EXPECT_NE(h.find("<td class=\"best\"><b>0.600</b></td>"), std::string::npos);
  EXPECT_NE(h.find("title=\"no positives\">—</td>"), std::string::npos);  // the undefined AUC-PR, with its reason
  EXPECT_NE(h.find("every technique has the same AUC-PR at tolerance 0"), std::string::npos);
  EXPECT_NE(h.find("<td><b>yes</b></td>"), std::string::npos);
  EXPECT_NE(h.find("Swapped (references as queries)"), std::string::npos);
  EXPECT_NE(s.provenance_html.find("precomputed:/b"), std::string::npos);
  EXPECT_NE(s.provenance_html.find("/data/route/ground_truth.csv"), std::string::npos);
  ASSERT_EQ(s.figures.size(), 2u);
  for (const auto& f : s.figures) EXPECT_TRUE(std::filesystem::exists(f)) << f;
  const plots::Figure fig = gt_sweep_figure(gt_sweep_sample());
  ASSERT_EQ(fig.panels.size(), 2u);
  ASSERT_EQ(fig.panels[0].series.size(), 2u);
  EXPECT_EQ(fig.panels[0].series[1].x, (std::vector<double>{0, 1}));  // tolerances only, the given GT in tables
  EXPECT_EQ(fig.panels[0].series[1].y, (std::vector<double>{0.2, 0.6}));
  EXPECT_EQ(fig.panels[1].series[1].x, (std::vector<double>{0}));  // the undefined point left out
}

TEST(GtSweepSection, ReportRebuildsFromTheFileAlone) {
  TempDir dir;
  results::write_gt_sweep_json(gt_sweep_sample(), dir.path() / "gt_sweep.json");
  const ReportOutput out = write_report_files(dir.path());
  std::ifstream in(out.html);
  std::stringstream html;
  html << in.rdbuf();
  EXPECT_NE(html.str().find("<h2 id=\"gt-sweep\">Ground-truth sweep</h2>"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "figures" / "gt_sweep_auc_pr.png"));
}

}  // namespace
}  // namespace vprbench::report
