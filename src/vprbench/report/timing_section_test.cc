// The timing section of the report and the measured curve in the eval report's platform-speed figure: a technique
// that timing.json holds gets FPS = 1 / t_R(Z) inside its measured range (interpolated log-log), the model
// outside it, and the caption text names what is measured.
#include <gtest/gtest.h>

#include "vprbench/report/plots/platform_speed_figure.h"
#include "vprbench/report/timing_section.h"
#include "vprbench/testing/synthetic_results.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

results::TimingDocument timing_section_document(const std::string& technique) {
  results::TimingDocument doc;
  doc.vprbench_version = "0";
  doc.created_utc = "2026-12-16T09:00:00Z";
  doc.command = "vprbench timing";
  doc.machine.cpu_model = "Test CPU";
  doc.machine.dnn_backends = {"opencv/cpu"};
  doc.method = "streamed";
  doc.complete = true;
  results::TimingRun run;
  run.technique = technique;
  run.encode_s = 0.001;
  run.match_s_per_pair = 1e-5;
  for (const auto& [z, t] : std::vector<std::pair<std::size_t, double>>{{100, 0.01}, {1000, 0.1}}) {
    results::TimingPoint p;
    p.z = z;
    p.distinct = z;
    p.samples_s = {t};
    p.cpu_samples_s = {t};
    p.cpu_median_s = t;
    p.median_s = p.min_s = p.max_s = t;
    p.model_s = 0.001 + static_cast<double>(z) * 1e-5;
    p.ratio = t / p.model_s;
    run.points.push_back(p);
  }
  doc.runs.push_back(run);
  return doc;
}

TEST(TimingSection, PlatformSpeedUsesTheMeasuredCurveInsideItsRange) {
  testing::SyntheticOptions options;
  options.techniques = 2;
  options.datasets = {{"d", 20, 0}};
  const auto data = testing::synthetic_document(options, "/nonexistent");
  const auto runs = data.runs_of("d");
  ASSERT_EQ(runs.size(), 2u);
  const auto* first = runs[0];
  const auto measured = timing_section_document(first->technique.name);
  report::plots::PlatformSpeedOptions speed;
  speed.map_sizes = {10, 100, 316.227766016838, 1000};
  const auto fig = report::plots::platform_speed_figure(data, "d", speed, &measured);
  ASSERT_TRUE(fig);
  ASSERT_EQ(fig->panels.size(), 4u);
  // Z = 10 is below the measured range: the model, from the eval's own t_e and t_m.
  const double model10 = 1.0 / (*first->timing.encode_s_per_image + 10 * *first->timing.match_s_per_pair);
  EXPECT_DOUBLE_EQ(fig->panels[0].series[0].y[0], model10);
  EXPECT_EQ(fig->panels[0].title.find("measured"), std::string::npos);
  // Measured sizes: 1 / t_R; halfway in log Z between 100 and 1000, halfway in log t between 0.01 and 0.1.
  EXPECT_DOUBLE_EQ(fig->panels[1].series[0].y[0], 100);
  EXPECT_NEAR(fig->panels[2].series[0].y[0], 1 / 0.0316227766016838, 1e-9);
  EXPECT_DOUBLE_EQ(fig->panels[3].series[0].y[0], 10);
  EXPECT_NE(fig->panels[3].title.find("(1 measured)"), std::string::npos) << fig->panels[3].title;
  // The other technique is not in timing.json: the model everywhere.
  const auto* second = runs[1];
  EXPECT_DOUBLE_EQ(fig->panels[3].series[1].y[0],
                   1.0 / (*second->timing.encode_s_per_image + 1000 * *second->timing.match_s_per_pair));
  EXPECT_EQ(report::plots::platform_speed_measured_text(data, "d", speed, &measured),
            first->technique.name + " at Z = 100, 316.228, 1000");
  EXPECT_EQ(report::plots::platform_speed_measured_text(data, "d", speed, nullptr), "");
}

TEST(TimingSection, DrawsTheFigureTableMachineAndSaysCpuOnly) {
  testing::TempDir dir;
  const auto section = report::build_timing_section(timing_section_document("hog"), dir.path());
  ASSERT_EQ(section.figures.size(), 2u);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "figures" / "timing_retrieval.png"));
  EXPECT_NE(section.body_html.find("id=\"timing\""), std::string::npos);
  EXPECT_NE(section.body_html.find("<td>1000</td><td>100.000 ms</td>"), std::string::npos);
  EXPECT_NE(section.body_html.find("Test CPU"), std::string::npos);
  EXPECT_NE(section.body_html.find("is CPU-only"), std::string::npos);
  EXPECT_TRUE(section.banner_html.empty());
}

}  // namespace
}  // namespace vprbench
