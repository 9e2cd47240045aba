// End to end over a synthetic OUTDIR (10 techniques x 2 datasets, per-query CSVs, small images): the report,
// its figures and its leaderboards, checked against results.json read independently of the report code.
#include "vprbench/report/html_report.h"

#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vprbench/core/error.h"
#include "vprbench/results/results_json.h"
#include "vprbench/testing/synthetic_results.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Decodes standard base64 (only for checking the report's data URIs).
std::string base64_decode(const std::string& text) {
  std::string out;
  int buffer = 0, bits = 0;
  for (const char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else
      break;  // '='
    buffer = (buffer << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((buffer >> bits) & 0xff);
    }
  }
  return out;
}

class HtmlReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir();
    testing::write_synthetic_outdir(dir_->path());
    (void)write_report_files(dir_->path());
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static const fs::path& out() { return dir_->path(); }
  static testing::TempDir* dir_;
};
testing::TempDir* HtmlReport::dir_ = nullptr;

const std::vector<std::string> kDatasets{"synthetic_corridor", "synthetic_tn"};

TEST_F(HtmlReport, WritesEveryFigureAsValidPng) {
  const std::map<std::string, cv::Size> expected{
      {"pr", {1200, 720}}, {"recall_at_n", {1200, 720}}, {"tp_gaps", {1200, 720}}, {"platform_speed", {1500, 920}}};
  for (const auto& ds : kDatasets) {
    for (const auto& [name, size] : expected) {
      const fs::path png = out() / "figures" / (ds + "_" + name + ".png");
      const cv::Mat img = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
      ASSERT_FALSE(img.empty()) << png;
      EXPECT_EQ(img.size(), size) << png;
      // Not a blank page: a figure has ink of several colours.
      const cv::Mat grey = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
      double lo = 0, hi = 0;
      cv::minMaxLoc(grey, &lo, &hi);
      EXPECT_LT(lo, 100) << png;
      EXPECT_GT(hi, 200) << png;
    }
  }
  // ROC only where there are true negatives.
  EXPECT_FALSE(fs::exists(out() / "figures" / "synthetic_corridor_roc.png"));
  EXPECT_EQ(cv::imread((out() / "figures" / "synthetic_tn_roc.png").string()).size(), cv::Size(1200, 720));
}

// Well-formed XML whose root is <svg> with width and height: checked by Python's XML parser where it exists
// (an independent parser), and in any case by the root element's text.
TEST_F(HtmlReport, WritesEveryFigureAsWellFormedSvg) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(out() / "figures")) {
    if (entry.path().extension() != ".svg") continue;
    ++count;
    const std::string text = slurp(entry.path());
    const std::smatch m = [&] {
      std::smatch match;
      std::regex_search(text, match, std::regex("<svg\\b[^>]*>"));
      return match;
    }();
    ASSERT_FALSE(m.empty()) << entry.path();
    EXPECT_TRUE(std::regex_search(m.str(), std::regex("\\bwidth=\"[0-9.]+(pt|px)?\""))) << m.str();
    EXPECT_TRUE(std::regex_search(m.str(), std::regex("\\bheight=\"[0-9.]+(pt|px)?\""))) << m.str();
    EXPECT_NE(text.rfind("</svg>"), std::string::npos);
  }
  EXPECT_EQ(count, 9);  // 4 + 5 figures (ROC on the dataset with true negatives only)
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "/usr/bin/python3 not found; skipping the XML parser check";
  const std::string script =
      "import sys, glob, xml.etree.ElementTree as ET\n"
      "for f in glob.glob(sys.argv[1] + '/*.svg'):\n"
      "    root = ET.parse(f).getroot()\n"
      "    assert root.tag.endswith('svg'), f\n"
      "    assert root.get('width') and root.get('height'), f\n";
  std::ofstream(out() / "check_svg.py") << script;
  const std::string cmd = "/usr/bin/python3 " + (out() / "check_svg.py").string() + " " + (out() / "figures").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

// RecallRate@N of a results.json run: "recall_at_n" is a list of {"n", "value"}.
json recall_at(const json& run, int n) {
  for (const auto& entry : run["metrics"]["recall_at_n"])
    if (entry["n"] == n) return entry["value"];
  return nullptr;
}

// The bold cells of every leaderboard are exactly the row maxima (minima for times and sizes), computed here
// from the raw results.json.
TEST_F(HtmlReport, BoldCellsAreTheTrueBests) {
  const json results = json::parse(slurp(out() / "results.json"));
  struct MetricDef {
    std::string id;
    bool higher;
    std::function<json(const json&)> get;
  };
  const std::vector<MetricDef> metrics{
      {"auc_pr", true, [](const json& r) { return r["metrics"]["auc_pr"]; }},
      {"recall_at_1", true, [](const json& r) { return recall_at(r, 1); }},
      {"recall_at_5", true, [](const json& r) { return recall_at(r, 5); }},
      {"recall_at_10", true, [](const json& r) { return recall_at(r, 10); }},
      {"extended_precision", true, [](const json& r) { return r["metrics"]["extended_precision"]; }},
      {"auc_roc", true, [](const json& r) { return r["metrics"]["auc_roc"]; }},
      {"encode_s", false, [](const json& r) { return r["timing"]["encode_s_per_image"]; }},
      {"match_s", false, [](const json& r) { return r["timing"]["match_s_per_pair"]; }},
      {"descriptor_bytes", false,
       [](const json& r) { return r.contains("descriptor") ? r["descriptor"]["bytes"] : json(nullptr); }}};
  using Key = std::tuple<std::string, std::string, std::string>;  // metric, dataset, technique
  std::set<Key> expected_best, expected_missing;
  int ties = 0;
  for (const auto& m : metrics) {
    std::map<std::string, std::vector<std::pair<std::string, double>>> rows;
    for (const auto& run : results["runs"]) {
      const json v = m.get(run);
      const std::string ds = run["dataset"]["name"], tech = run["technique"]["name"];
      if (v.is_null())
        expected_missing.insert({m.id, ds, tech});
      else
        rows[ds].push_back({tech, v.get<double>()});
    }
    for (const auto& [ds, cells] : rows) {
      double best = cells.front().second;
      for (const auto& [t, v] : cells) best = m.higher ? std::max(best, v) : std::min(best, v);
      int n = 0;
      for (const auto& [t, v] : cells)
        if (v == best) {
          expected_best.insert({m.id, ds, t});
          ++n;
        }
      ties += n > 1;
    }
  }
  EXPECT_GT(ties, 0) << "the synthetic data should exercise ties (RecallRate@10 = 1)";

  const std::string html = slurp(out() / "report.html");
  std::set<Key> bold, missing;
  int cells = 0;
  const std::regex cell(
      "<td( class=\"(best|missing)\")? data-dataset=\"([^\"]*)\" data-technique=\"([^\"]*)\" "
      "data-metric=\"([^\"]*)\"[^>]*>(.*?)</td>");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), cell); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    ++cells;
    const Key key{m[5], m[3], m[4]};
    if (m[2] == "best") {
      bold.insert(key);
      EXPECT_EQ(m[6].str().rfind("<b>", 0), 0u) << m.str();
    } else {
      EXPECT_EQ(m[6].str().find("<b>"), std::string::npos) << m.str();
    }
    if (m[2] == "missing") {
      missing.insert(key);
      EXPECT_EQ(m[6].str(), "—");
      EXPECT_NE(m.str().find("title=\""), std::string::npos) << m.str();
    }
  }
  EXPECT_EQ(cells, 9 * 2 * 10);
  EXPECT_EQ(bold, expected_best);
  EXPECT_EQ(missing, expected_missing);
}

TEST_F(HtmlReport, IsSelfContained) {
  const std::string html = slurp(out() / "report.html");
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
  EXPECT_EQ(html.find("url("), std::string::npos);
  // Every image is an inline PNG that decodes; 5 + 6 figures (ROC once) incl. the two exemplar grids.
  // (Found by hand: std::regex recurses per character and overflows the stack on megabytes of base64.)
  int images = 0;
  const std::string prefix = "src=\"data:image/png;base64,";
  for (std::size_t at = html.find(prefix); at != std::string::npos; at = html.find(prefix, at + 1)) {
    const std::size_t begin = at + prefix.size(), end = html.find('"', begin);
    ASSERT_NE(end, std::string::npos);
    EXPECT_EQ(html.compare(html.rfind('<', at), 10, "<img alt=\""), 0);  // only <img> tags carry data URIs
    const std::string bytes = base64_decode(html.substr(begin, end - begin));
    const cv::Mat decoded = cv::imdecode(std::vector<uchar>(bytes.begin(), bytes.end()), cv::IMREAD_COLOR);
    EXPECT_FALSE(decoded.empty());
    ++images;
  }
  EXPECT_EQ(images, 11);
  EXPECT_EQ(html.find("<img src"), std::string::npos);
  // How the results were made.
  EXPECT_NE(html.find("How these results were made"), std::string::npos);
  EXPECT_NE(html.find("synthetic:HOG,seed=0"), std::string::npos);
  EXPECT_NE(html.find("hostname: synthetic"), std::string::npos);
}

// Exemplar grid: layout 8 px margins, 120 px high tiles (160 wide for 160x120 images) in 5 px frames, a 34 px
// header and 26 px captions; columns query, 10 techniques, ground truth. Frame colours follow the CSV.
TEST_F(HtmlReport, ExemplarFramesAreGreenWhenCorrectAndRedWhenWrong) {
  for (const auto& ds : kDatasets) {
    const cv::Mat grid = cv::imread((out() / "figures" / (ds + "_exemplars.png")).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(grid.empty());
    const int cell_w = 160 + 10 + 8, cell_h = 120 + 10 + 26 + 8;
    ASSERT_EQ(grid.cols, 8 + 12 * cell_w);
    ASSERT_EQ(grid.rows, 34 + 4 * cell_h + 8);
    const int queries = ds == "synthetic_corridor" ? 111 : 200;
    const auto names = testing::synthetic_technique_names(10);
    int green = 0, red = 0;
    for (int row = 0; row < 4; ++row) {
      const int q = static_cast<int>((row + 0.5) * queries / 4);  // evenly spread queries
      for (int t = 0; t < 10; ++t) {
        std::ifstream csv(out() / "per_query" / ds / (names[static_cast<std::size_t>(t)] + ".csv"));
        std::string line;
        for (int i = 0; i <= q + 1; ++i) std::getline(csv, line);  // header, then rows 0..q
        std::stringstream fields(line);
        std::string query, top1, score, correct;
        std::getline(fields, query, ',');
        std::getline(fields, top1, ',');
        std::getline(fields, score, ',');
        std::getline(fields, correct, ',');
        ASSERT_EQ(std::stoi(query), q);
        const cv::Vec3b px = grid.at<cv::Vec3b>(34 + row * cell_h + 2, 8 + (t + 1) * cell_w + 2);  // BGR
        if (correct == "1") {
          EXPECT_GT(px[1], 150) << ds << " q" << q << " t" << t;
          EXPECT_LT(px[2], 100) << ds << " q" << q << " t" << t;
          ++green;
        } else {
          EXPECT_GT(px[2], 150) << ds << " q" << q << " t" << t;
          EXPECT_LT(px[1], 100) << ds << " q" << q << " t" << t;
          ++red;
        }
      }
    }
    EXPECT_GT(green, 0);
    EXPECT_GT(red, 0);
  }
}

TEST_F(HtmlReport, CompleteResultsShowNoIncompleteBanner) {
  EXPECT_EQ(slurp(out() / "report.html").find("class=\"banner\""), std::string::npos);
}

// A report of an incomplete results.json ("complete": false, as after a signal or a failed run): the banner
// at the top names the interrupted run and the runs missing from the grid.
std::string report_of_incomplete(const std::optional<results::Interruption>& interrupted) {
  testing::TempDir dir;
  // 3 techniques x 2 datasets, stopped during CoHOG on b: a x {HOG, CoHOG, AlexNet} and b x HOG are done.
  results::ResultsDocument doc = testing::synthetic_document({3, {{"a", 30, 0}, {"b", 30, 5}}, 3}, "/nonexistent");
  doc.runs.resize(4);
  doc.complete = false;
  doc.interrupted = interrupted;
  results::write_results_json(dir.path() / "results.json", doc);
  ReportOptions options;
  options.exemplars = false;
  return slurp(write_report_files(dir.path(), options).html);
}

TEST(HtmlReportIncomplete, BannerNamesTheInterruptedRunAndTheMissingOnes) {
  const std::string html = report_of_incomplete(results::Interruption{"b", "CoHOG", "SIGINT"});
  const std::size_t banner = html.find("<div class=\"banner\" id=\"incomplete\"><b>Incomplete results.</b>");
  ASSERT_NE(banner, std::string::npos) << html.substr(0, 3000);
  EXPECT_LT(banner, html.find("id=\"leaderboards\""));  // above everything it qualifies
  const std::string text = html.substr(banner, html.find("</div>", banner) - banner);
  EXPECT_NE(text.find("Stopped by SIGINT while running technique “CoHOG” on dataset “b”"), std::string::npos) << text;
  EXPECT_NE(text.find("Runs missing from results.json: on “b”: “CoHOG”, “AlexNet”."), std::string::npos) << text;
}

TEST(HtmlReportIncomplete, BannerWithoutInterruptionStillWarns) {
  const std::string html = report_of_incomplete(std::nullopt);
  const std::size_t banner = html.find("<div class=\"banner\" id=\"incomplete\">");
  ASSERT_NE(banner, std::string::npos);
  const std::string text = html.substr(banner, html.find("</div>", banner) - banner);
  EXPECT_EQ(text.find("Stopped by"), std::string::npos) << text;
  EXPECT_NE(text.find("on “b”: “CoHOG”, “AlexNet”."), std::string::npos) << text;
}

TEST(HtmlReportErrors, MissingResultsJsonNamesTheFileAndWritesNothing) {
  testing::TempDir dir;
  try {
    (void)write_report_files(dir.path());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find((dir.path() / "results.json").string()), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir.path() / "report.html"));
}

TEST(HtmlReportErrors, BadOptionsAreRejectedBeforeWriting) {
  testing::TempDir dir;
  testing::write_synthetic_outdir(dir.path(), {}, false);
  ReportOptions options;
  options.frames_per_metre = 0;
  EXPECT_THROW((void)write_report_files(dir.path(), options), Error);
  options = {};
  options.map_sizes = {100, -1};
  EXPECT_THROW((void)write_report_files(dir.path(), options), Error);
  EXPECT_FALSE(fs::exists(dir.path() / "report.html"));
}

TEST(HtmlReportErrors, MissingImagesSkipTheExemplarsOnly) {
  testing::TempDir dir;
  testing::write_synthetic_outdir(dir.path(), {}, false);
  const ReportOutput out = write_report_files(dir.path());
  EXPECT_TRUE(fs::exists(out.html));
  EXPECT_FALSE(fs::exists(dir.path() / "figures" / "synthetic_tn_exemplars.png"));
  const std::string html = slurp(out.html);
  EXPECT_NE(html.find("Exemplar matches not drawn: dataset images not found"), std::string::npos);
}

TEST(ReportCli, RebuildsFromResultsJsonAndFailsWithOneLine) {
  testing::TempDir dir;
  testing::write_synthetic_outdir(dir.path(), {{2}, {{"tiny", 30, 5}}, 3}, false);
  const std::string bin = testing::vprbench_binary();
  const std::string ok = bin + " report " + dir.path().string() + " -K 1 -Z 10,100 --no-exemplars > " +
                         (dir.path() / "stdout.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(ok.c_str()), 0) << slurp(dir.path() / "stdout.txt");
  EXPECT_TRUE(fs::exists(dir.path() / "report.html"));
  EXPECT_TRUE(fs::exists(dir.path() / "figures" / "tiny_platform_speed.svg"));
  EXPECT_NE(slurp(dir.path() / "report.html").find("K = 1 frames per metre"), std::string::npos);

  const fs::path empty = dir.path() / "empty";
  fs::create_directories(empty);
  const std::string bad = bin + " report " + empty.string() + " 2> " + (dir.path() / "stderr.txt").string();
  const int raw = std::system(bad.c_str());
  EXPECT_EQ(WEXITSTATUS(raw), 1);
  const std::string err = slurp(dir.path() / "stderr.txt");
  EXPECT_NE(err.find((empty / "results.json").string()), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

// The real thing: the ten precomputed corridor techniques through `vprbench eval --protocol vprbench`, then the
// report. The bold AUC-PR / AUC-ROC / RecallRate@1 cells must be the techniques that expected_metrics.csv
// (scikit-learn, computed independently) ranks first.
TEST(ReportOnCorridor, BoldCellsMatchTheScikitLearnReference) {
  VPRBENCH_REQUIRE_SHARED(pre, "reference_outputs/vprbench_precomputed/corridor");
  const fs::path dataset = pre_root->string() + "/datasets/corridor";
  const fs::path expected = pre.parent_path() / "expected_metrics.csv";
  testing::TempDir dir;
  std::string cmd = testing::vprbench_binary() + " eval --protocol vprbench --no-report --dataset " + dataset.string();
  for (const char* t : {"HOG", "CoHOG", "AlexNet_VPR", "AMOSNet", "HybridNet", "CALC", "NetVLAD", "RegionVLAD",
                        "ap-gem-r101", "denseVLAD"})
    cmd += " --technique precomputed:" + (pre / t).string();
  cmd += " --out " + dir.path().string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  (void)write_report_files(dir.path());

  // expected_metrics.csv: dataset,method,Q,R,auc_pr,auc_roc,accuracy_top1,recall_at_1,...
  std::ifstream csv(expected);
  std::string line;
  std::getline(csv, line);
  std::map<std::string, std::pair<std::string, double>> best;  // column -> (method, value)
  const std::map<std::string, int> columns{{"auc_pr", 4}, {"auc_roc", 5}, {"recall_at_1", 7}};
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    for (const auto& [name, col] : columns) {
      const double v = std::stod(f[static_cast<std::size_t>(col)]);
      if (!best.count(name) || v > best[name].second) best[name] = {f[1], v};
    }
  }
  ASSERT_EQ(best.size(), 3u);
  const std::string html = slurp(dir.path() / "report.html");
  for (const auto& [metric, winner] : best) {
    // Bold where the paired test says the best beats the runner-up, shaded ("best-ns") where it cannot.
    const std::string cell =
        " data-dataset=\"corridor\" data-technique=\"" + winner.first + "\" data-metric=\"" + metric + "\"";
    EXPECT_TRUE(html.find("<td class=\"best\"" + cell) != std::string::npos ||
                html.find("<td class=\"best-ns\"" + cell) != std::string::npos)
        << metric << " best should be " << winner.first;
  }
  EXPECT_TRUE(fs::exists(dir.path() / "figures" / "corridor_exemplars.png"));
  EXPECT_TRUE(fs::exists(dir.path() / "figures" / "corridor_roc.svg"));
}

}  // namespace
}  // namespace vprbench
