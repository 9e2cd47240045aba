// The invariance part of the report over the synthetic invariance document (2 sets x 3 axes x 3 techniques):
// its figures, its section, and its leaderboard cells checked against numbers the test works out itself from
// the document's curves (not from the report's own formatting).
#include "vprbench/report/invariance_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "vprbench/core/error.h"
#include "vprbench/results/invariance_json.h"
#include "vprbench/testing/synthetic_invariance.h"
#include "vprbench/testing/synthetic_results.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + what.size())) ++n;
  return n;
}

// The three technique names, one of them needing escaping: written by hand, escaped by hand.
const std::vector<std::string> kTechniques{"HOG", "Co<HOG>&", "NetVLAD"};
const std::vector<std::string> kEscaped{"HOG", "Co&lt;HOG&gt;&amp;", "NetVLAD"};
std::string escaped(const std::string& technique) {
  return kEscaped[static_cast<std::size_t>(std::find(kTechniques.begin(), kTechniques.end(), technique) -
                                           kTechniques.begin())];
}

// A leaderboard cell by its data attributes: its text (bold removed) and whether it is marked best.
struct Cell {
  std::string text;
  bool best = false;
  bool found = false;
};
Cell cell(const std::string& html, const std::string& set, const std::string& technique, const std::string& axis,
          const std::string& column) {
  const std::string key = "data-set=\"" + set + "\" data-technique=\"" + escaped(technique) + "\" data-axis=\"" + axis +
                          "\" data-column=\"" + column + "\"";
  const auto at = html.find(key);
  if (at == std::string::npos) return {};
  const auto open = html.rfind("<td", at);
  const auto content = html.find('>', at) + 1;
  std::string text = html.substr(content, html.find("</td>", content) - content);
  const bool bold = text.rfind("<b>", 0) == 0;
  if (bold) text = text.substr(3, text.size() - 7);
  return {text, html.substr(open, at - open).find("class=\"best\"") != std::string::npos && bold, true};
}

// The test's own reading of the curves: ABC = sum of same - different; the limit = the first step whose same
// score is at or below the axis's highest different score; the original's shoelace area of the polygon
// (i, same_i) then (i, different_i).
double area_of(const results::InvarianceAxisResult& a) {
  double sum = 0;
  for (const auto& p : a.points) sum += p.same - p.different;
  return sum;
}
int limit_of(const results::InvarianceAxisResult& a) {
  double top = -1e300;
  for (const auto& p : a.points) top = std::max(top, p.different);
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i].same <= top) return static_cast<int>(i);
  return -1;
}
double shoelace_of(const results::InvarianceAxisResult& a) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < a.points.size(); ++i) x.push_back(static_cast<double>(i)), y.push_back(a.points[i].same);
  for (std::size_t i = 0; i < a.points.size(); ++i)
    x.push_back(static_cast<double>(i)), y.push_back(a.points[i].different);
  double twice = 0;
  for (std::size_t k = 0; k < x.size(); ++k) twice += x[k] * y[(k + 1) % x.size()] - x[(k + 1) % x.size()] * y[k];
  return std::abs(twice) / 2;
}
std::string two_decimals(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

class InvarianceReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir();
    doc_ = new results::InvarianceDocument(testing::synthetic_invariance_document({"vprbench", kTechniques}));
    report::write_invariance_report(*doc_, dir_->path());
    html_ = new std::string(slurp(dir_->path() / "report.html"));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete doc_;
    delete html_;
  }
  static const fs::path& out() { return dir_->path(); }
  static testing::TempDir* dir_;
  static results::InvarianceDocument* doc_;
  static std::string* html_;
};
testing::TempDir* InvarianceReport::dir_ = nullptr;
results::InvarianceDocument* InvarianceReport::doc_ = nullptr;
std::string* InvarianceReport::html_ = nullptr;

TEST_F(InvarianceReport, OneSanePngPerSetAndAxisWithEveryTechniqueColour) {
  // The file stems by hand: "gardens variations" has a space, which becomes '_'.
  int pngs = 0;
  for (const auto& entry : fs::directory_iterator(out() / "figures")) pngs += entry.path().extension() == ".png";
  EXPECT_EQ(pngs, 6);
  // tab10's first three colours (BGR, as OpenCV reads them): blue, orange, green.
  const std::vector<cv::Vec3b> colours{{180, 119, 31}, {14, 127, 255}, {44, 160, 44}};
  for (const std::string set : {"corridor-variations", "gardens_variations"})
    for (const std::string axis : {"yaw", "exposure", "viewpoint"}) {
      const fs::path png = out() / "figures" / ("invariance_" + set + "_" + axis + ".png");
      EXPECT_TRUE(fs::exists(out() / "figures" / ("invariance_" + set + "_" + axis + ".svg"))) << png;
      const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
      ASSERT_FALSE(img.empty()) << png;
      EXPECT_EQ(img.size(), cv::Size(1200, 720)) << png;
      for (const auto& c : colours) {
        int n = 0;
        for (int y = 0; y < img.rows; ++y)
          for (int x = 0; x < img.cols; ++x) n += img.at<cv::Vec3b>(y, x) == c;
        EXPECT_GT(n, 100) << png << ": too few pixels of colour " << c;
      }
    }
}

TEST_F(InvarianceReport, SectionExplainsTheCurvesAndTheReportHasOnlyIt) {
  const std::string& html = *html_;
  EXPECT_NE(html.find("<h1>VPR invariance report</h1>"), std::string::npos);
  const auto section = html.find("<h2 id=\"invariance\">Invariance</h2>");
  ASSERT_NE(section, std::string::npos);
  EXPECT_NE(html.find("keyframe of place A", section), std::string::npos);
  EXPECT_NE(html.find("its ideal (same 1, different 0 at every step) is n", section), std::string::npos);
  EXPECT_NE(html.find("no longer outscores every place-B image", section), std::string::npos);
  EXPECT_NE(html.find("<h3 id=\"inv-gardens_variations\">gardens variations</h3>"), std::string::npos);
  EXPECT_NE(html.find("href=\"#inv-corridor-variations\""), std::string::npos);
  EXPECT_EQ(count(html, "data:image/png;base64,"), 6u);
  // No results.json: no evaluation sections; the provenance is the analysis's.
  EXPECT_EQ(html.find("id=\"leaderboards\""), std::string::npos);
  const auto provenance = html.find("<h2 id=\"provenance\">");
  ASSERT_NE(provenance, std::string::npos);
  EXPECT_GT(provenance, section);
  EXPECT_NE(html.find("vprbench version (invariance.json)", provenance), std::string::npos);
  EXPECT_NE(html.find("synthetic_invariance (test data, not a measurement)", provenance), std::string::npos);
  EXPECT_NE(html.find("cnn:model=netvlad.onnx", provenance), std::string::npos);
  EXPECT_EQ(html.find("class=\"banner\""), std::string::npos);  // complete
}

TEST_F(InvarianceReport, AbcAndLimitCellsAreTheCurvesOwn) {
  int limits = 0, nones = 0;
  for (const auto& run : doc_->runs)
    for (const auto& a : run.axes) {
      const std::string where = run.set + " / " + run.technique.name + " / " + a.axis;
      const Cell abc = cell(*html_, run.set, run.technique.name, a.axis, "abc");
      ASSERT_TRUE(abc.found) << where;
      EXPECT_EQ(abc.text, two_decimals(area_of(a)) + " / " + std::to_string(a.points.size())) << where;
      const int limit = limit_of(a);
      std::ostringstream expected;
      if (limit < 0) {
        expected << "none";
        ++nones;
      } else {
        expected << a.points[static_cast<std::size_t>(limit)].value << " " << a.unit;
        ++limits;
      }
      EXPECT_EQ(cell(*html_, run.set, run.technique.name, a.axis, "limit").text, expected.str()) << where;
    }
  // The construction gives both kinds, and these by hand: HOG fails on yaw at 21 deg in the first set (its
  // same score exp(-(21/20)^2) + ripple = 0.33 falls under the different curve's peak 0.35); CoHOG never does.
  EXPECT_GT(limits, 0);
  EXPECT_GT(nones, 0);
  EXPECT_EQ(cell(*html_, "corridor-variations", "HOG", "yaw", "limit").text, "21 deg");
  EXPECT_EQ(cell(*html_, "corridor-variations", "Co<HOG>&", "yaw", "limit").text, "none");
  EXPECT_EQ(cell(*html_, "corridor-variations", "HOG", "exposure", "limit").text, "-2 EV");
}

TEST_F(InvarianceReport, BestAbcAndLatestLimitAreBold) {
  for (const auto& set : doc_->sets)
    for (const std::string axis : {"yaw", "exposure", "viewpoint"}) {
      double best_area = -1e300;
      int best_limit = -2;  // none beats every step
      for (const auto& t : kTechniques)
        for (const auto& a : doc_->find(set.name, t)->axes)
          if (a.axis == axis) {
            best_area = std::max(best_area, area_of(a));
            const int l = limit_of(a);
            best_limit = std::max(best_limit, l < 0 ? 1 << 30 : l);
          }
      for (const auto& t : kTechniques)
        for (const auto& a : doc_->find(set.name, t)->axes)
          if (a.axis == axis) {
            const int l = limit_of(a);
            EXPECT_EQ(cell(*html_, set.name, t, axis, "abc").best, area_of(a) == best_area) << set.name << t << axis;
            EXPECT_EQ(cell(*html_, set.name, t, axis, "limit").best, (l < 0 ? 1 << 30 : l) == best_limit)
                << set.name << t << axis;
            EXPECT_FALSE(cell(*html_, set.name, t, axis, "missing").best);
            EXPECT_FALSE(cell(*html_, set.name, t, axis, "shoelace").best);
          }
    }
}

TEST_F(InvarianceReport, MissingImagesAreCountedPerAxis) {
  // By construction one image is missing: gardens' different-place image at the last viewpoint.
  for (const auto& t : kTechniques) {
    EXPECT_EQ(cell(*html_, "gardens variations", t, "viewpoint", "missing").text, "1");
    EXPECT_EQ(cell(*html_, "gardens variations", t, "yaw", "missing").text, "0");
    EXPECT_EQ(cell(*html_, "corridor-variations", t, "viewpoint", "missing").text, "0");
  }
  EXPECT_NE(html_->find("289 images, 1 missing"), std::string::npos);
  EXPECT_NE(html_->find("×: a missing image (scored 0)"), std::string::npos);
}

TEST_F(InvarianceReport, ShoelaceColumnUnderVprbenchOnly) {
  EXPECT_EQ(count(*html_, "data-column=\"shoelace\""), 2u * 3u * 3u);
  EXPECT_NE(html_->find("Original's value<sup>*</sup>"), std::string::npos);
  EXPECT_NE(html_->find("two flat curves at 1 and 0 give 0, not n"), std::string::npos);
  for (const auto& run : doc_->runs)
    for (const auto& a : run.axes)
      EXPECT_EQ(cell(*html_, run.set, run.technique.name, a.axis, "shoelace").text, two_decimals(shoelace_of(a)));

  testing::TempDir dir;
  report::write_invariance_report(testing::synthetic_invariance_document({"standard", kTechniques}), dir.path());
  const std::string standard = slurp(dir.path() / "report.html");
  EXPECT_NE(standard.find("data-column=\"abc\""), std::string::npos);
  EXPECT_EQ(standard.find("data-column=\"shoelace\""), std::string::npos);
  EXPECT_EQ(standard.find("Original's value"), std::string::npos);
}

TEST_F(InvarianceReport, TechniqueNamesAreEscaped) {
  EXPECT_EQ(html_->find("Co<HOG>"), std::string::npos);
  // Row heads of both tables, the cells' attributes, the runs table.
  EXPECT_EQ(count(*html_, "<th scope=\"row\">Co&lt;HOG&gt;&amp;</th>"), 2u);
  EXPECT_GT(count(*html_, "data-technique=\"Co&lt;HOG&gt;&amp;\""), 20u);
  EXPECT_NE(html_->find("<td>Co&lt;HOG&gt;&amp;</td>"), std::string::npos);
}

TEST(InvarianceReportWithEvaluation, BothSectionsAndBothProvenancesStay) {
  testing::TempDir dir;
  testing::write_synthetic_outdir(dir.path(), {2, {{"tiny", 30, 5}}, 3}, false);
  report::write_invariance_report(testing::synthetic_invariance_document(), dir.path());
  const std::string html = slurp(dir.path() / "report.html");
  EXPECT_NE(html.find("<h1>VPR evaluation report</h1>"), std::string::npos);
  const auto leaderboards = html.find("id=\"leaderboards\""), invariance = html.find("id=\"invariance\""),
             provenance = html.find("id=\"provenance\"");
  ASSERT_NE(leaderboards, std::string::npos);
  ASSERT_NE(invariance, std::string::npos);
  EXPECT_LT(leaderboards, invariance);
  EXPECT_LT(invariance, provenance);
  EXPECT_LT(html.find("id=\"provenance-evaluation\""), html.find("id=\"provenance-invariance\""));
  EXPECT_GT(html.find("id=\"provenance-evaluation\""), provenance);
  EXPECT_TRUE(fs::exists(dir.path() / "figures" / "tiny_pr.png"));
  EXPECT_TRUE(fs::exists(dir.path() / "figures" / "invariance_corridor-variations_yaw.png"));
}

TEST(InvarianceReportIncomplete, BannerNamesTheMissingRunAndItsRowIsEmpty) {
  testing::TempDir dir;
  auto doc = testing::synthetic_invariance_document();
  doc.complete = false;
  doc.runs.pop_back();  // gardens variations x NetVLAD
  report::write_invariance_report(doc, dir.path());
  const std::string html = slurp(dir.path() / "report.html");
  const auto banner = html.find("<div class=\"banner\" id=\"incomplete-invariance\">");
  ASSERT_NE(banner, std::string::npos);
  EXPECT_LT(banner, html.find("id=\"invariance\""));
  EXPECT_NE(html.find("Runs missing from invariance.json: on “gardens variations”: “NetVLAD”.", banner),
            std::string::npos);
  const std::string key =
      "data-set=\"gardens variations\" data-technique=\"NetVLAD\" data-axis=\"yaw\" "
      "data-column=\"abc\" title=\"not run on this set\">—</td>";
  EXPECT_NE(html.find(key), std::string::npos);
}

TEST(InvarianceReportTenTechniques, EveryTechniqueKeepsItsColour) {
  testing::TempDir dir;
  report::write_invariance_report(
      testing::synthetic_invariance_document({"vprbench", testing::synthetic_invariance_technique_names(10)}),
      dir.path());
  const cv::Mat img = cv::imread((dir.path() / "figures" / "invariance_corridor-variations_yaw.png").string());
  ASSERT_FALSE(img.empty());
  // tab10's tenth colour (23, 190, 207), BGR here: the tenth technique is drawn.
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) n += img.at<cv::Vec3b>(y, x) == cv::Vec3b(207, 190, 23);
  EXPECT_GT(n, 100);
}

// `vprbench report OUTDIR` on a folder holding only invariance.json.
TEST(InvarianceReportCli, RebuildsFromInvarianceJsonAlone) {
  testing::TempDir dir;
  try {
    results::write_invariance_json(testing::synthetic_invariance_document(), dir.path() / "invariance.json");
  } catch (const Error& e) {
    if (std::string(e.what()).find("not yet (stub") != std::string::npos)
      GTEST_SKIP() << "invariance.json writer/reader not on this branch (stub): " << e.what();
    throw;
  }
  const std::string cmd = testing::vprbench_binary() + " report " + dir.path().string() + " > " +
                          (dir.path() / "out.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dir.path() / "out.txt");
  const std::string html = slurp(dir.path() / "report.html");
  EXPECT_NE(html.find("<h2 id=\"invariance\">Invariance</h2>"), std::string::npos);
  EXPECT_EQ(html.find("id=\"leaderboards\""), std::string::npos);
  EXPECT_TRUE(fs::exists(dir.path() / "figures" / "invariance_gardens_variations_viewpoint.png"));
}

}  // namespace
}  // namespace vprbench
