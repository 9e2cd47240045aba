// `vprbench convert` through the real binary: the VPR-Bench template written from a dataset (links and copies,
// ground_truth_new.npy that numpy loads), evaluated to the same metrics as its source; csv lists; the refused
// cases, each one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vprbench/dataset/dataset.h"
#include "vprbench/dataset/dataset_layouts.h"
#include "vprbench/dataset/writers/dataset_writers.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::run_cli;
using testing::run_cli_with_stdout;
using testing::write_scores;
using testing::write_text;

void cv_expect_one_line_error(const CliResult& result, const std::string& must_contain) {
  EXPECT_EQ(result.status, 1) << result.err;
  EXPECT_NE(result.err.find("vprbench: error: "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(must_contain), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
}

// 5 queries, 6 refs, images told apart by colour; query 1 is a new place and query 3 sees two refs.
fs::path cv_make_source(const fs::path& root) {
  fs::create_directories(root / "query");
  fs::create_directories(root / "ref");
  for (int i = 0; i < 6; ++i) {
    const cv::Mat image(8, 8, CV_8UC3, cv::Scalar(40 * i, 20, 30));
    if (i < 5) cv::imwrite((root / "query" / (std::to_string(i) + ".png")).string(), image);
    cv::imwrite((root / "ref" / (std::to_string(i) + ".png")).string(), image);
  }
  write_text(root / "ground_truth.csv", "query,refs\n0,0 1\n1,\n2,2\n3,3 4\n4,5\n");
  return root;
}

nlohmann::json cv_metrics_of(const fs::path& out) {
  std::ifstream in(out / "results.json");
  const nlohmann::json results = nlohmann::json::parse(in);
  return results.at("runs").at(0).at("metrics");
}

class ConvertCommand : public ::testing::Test {
 protected:
  testing::TempDir dir;
  CliResult convert(const std::string& args) { return run_cli_with_stdout("convert " + args, dir.path()); }
};

TEST_F(ConvertCommand, ToVprbenchWritesLinksAndAGroundTruthThatEvaluatesTheSame) {
  const fs::path source = cv_make_source(dir.path() / "src");
  const fs::path out = dir.path() / "out";
  const CliResult r = convert("--from " + source.string() + " --to vprbench --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("(vprbench-template, 5 queries, 6 refs)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("11 images linked"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::is_symlink(out / "query" / "0000004.png"));
  EXPECT_EQ(fs::read_symlink(out / "ref" / "0000005.png"), fs::absolute(source / "ref" / "5.png"));
  EXPECT_FALSE(fs::exists(out / "query" / "0000005.png"));
  // No partial folder is left beside OUT.
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find(".out.partial"), std::string::npos) << entry.path();

  const Dataset converted = load_dataset(out);
  EXPECT_EQ(converted.layout, "vprbench-template");
  EXPECT_EQ(converted.ground_truth.refs, (std::vector<std::vector<int>>{{0, 1}, {}, {2}, {3, 4}, {5}}));

  std::ifstream about_in(out / "convert.json");
  const nlohmann::json about = nlohmann::json::parse(about_in);
  EXPECT_EQ(about.at("to"), "vprbench");
  EXPECT_EQ(about.at("images"), "symbolic links");
  EXPECT_EQ(about.at("source").at("layout"), "vprbench-template");
  EXPECT_EQ(about.at("source").at("true_negatives"), 1);
  EXPECT_NE(about.at("command").get<std::string>().find("convert"), std::string::npos);

  // The same precomputed scores on both folders give the same metrics, curves included.
  const fs::path scores = write_scores(dir.path() / "s.npy", 5, 6);
  for (const auto& [dataset, result] : {std::pair{source, "e1"}, std::pair{out, "e2"}}) {
    const CliResult e =
        run_cli("eval --no-report --dataset " + dataset.string() + " --technique precomputed:" + scores.string() +
                    " --out " + (dir.path() / result).string(),
                dir.path());
    ASSERT_EQ(e.status, 0) << e.err;
  }
  const auto m1 = cv_metrics_of(dir.path() / "e1"), m2 = cv_metrics_of(dir.path() / "e2");
  EXPECT_FALSE(m1.empty());
  EXPECT_EQ(m1, m2);
}

TEST_F(ConvertCommand, CopyWritesRegularFilesWithTheSourceBytes) {
  const fs::path source = cv_make_source(dir.path() / "src");
  const fs::path out = dir.path() / "out";
  const CliResult r = convert("--from " + source.string() + " --to vprbench --copy --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("11 images copied"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::is_symlink(out / "query" / "0000002.png"));
  EXPECT_EQ(testing::read_text(out / "query" / "0000002.png"), testing::read_text(source / "query" / "2.png"));
}

TEST_F(ConvertCommand, NumpyLoadsTheWrittenGroundTruth) {
  if (!fs::exists("/usr/bin/python3") || std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 with numpy not found; skipping the numpy check";
  const fs::path source = cv_make_source(dir.path() / "src");
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(convert("--from " + source.string() + " --to vprbench --out " + out.string()).status, 0);
  const std::string command =
      "/usr/bin/python3 -c \"import numpy as np; a = np.load('" + (out / "ground_truth_new.npy").string() +
      "', allow_pickle=True); print(a.shape, a.tolist())\" > " + (dir.path() / "np.out").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << testing::read_text(dir.path() / "np.out");
  EXPECT_EQ(testing::read_text(dir.path() / "np.out"),
            "(5, 2) [[0, [0, 1]], [1, [-1]], [2, [2]], [3, [3, 4]], [4, [5]]]\n");
}

TEST_F(ConvertCommand, ToCsvWritesListsAndAGroundTruthTheCsvReaderReads) {
  const fs::path source = cv_make_source(dir.path() / "src");
  const fs::path out = dir.path() / "out";
  const CliResult r = convert("--from " + source.string() + " --to csv --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(testing::read_text(out / "ground_truth.csv"), "query,refs\n0,0 1\n1,\n2,2\n3,3 4\n4,5\n");
  std::string refs;
  for (int i = 0; i < 6; ++i) refs += fs::absolute(source / "ref" / (std::to_string(i) + ".png")).string() + "\n";
  EXPECT_EQ(testing::read_text(out / "database.txt"), refs);
  const std::string queries = testing::read_text(out / "queries.txt");
  EXPECT_EQ(std::count(queries.begin(), queries.end(), '\n'), 5);
  EXPECT_EQ(load_ground_truth_file(out / "ground_truth.csv", 6).refs.size(), 5u);
  EXPECT_TRUE(fs::exists(out / "convert.json"));
}

TEST_F(ConvertCommand, GroundTruthOnlySourceBecomesGroundTruthNewNpy) {
  const fs::path source = testing::make_dataset(dir.path() / "gt", 4, /*with_images=*/false);
  const fs::path out = dir.path() / "out";
  const CliResult r = convert("--from " + source.string() + " --to vprbench --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("0 images"), std::string::npos) << r.out;
  EXPECT_EQ(load_ground_truth_file(out / "ground_truth_new.npy", 4).refs,
            (std::vector<std::vector<int>>{{0}, {1}, {2}, {3}}));
  EXPECT_FALSE(fs::exists(out / "query"));
}

TEST_F(ConvertCommand, RefusedCasesAreOneLineEach) {
  const fs::path source = cv_make_source(dir.path() / "src");
  const fs::path out = dir.path() / "out";
  write_text(dir.path() / "full" / "x.txt", "something");
  cv_expect_one_line_error(
      convert("--from " + source.string() + " --to vprbench --out " + (dir.path() / "full").string()),
      "--out is not empty");
  cv_expect_one_line_error(
      convert("--from " + source.string() + " --to vprbench --force --out " + (dir.path() / "full").string()),
      "--force replaces only a folder that convert wrote");
  EXPECT_TRUE(fs::exists(dir.path() / "full" / "x.txt"));
  cv_expect_one_line_error(convert("--from " + source.string() + " --to kitti --out " + out.string()),
                           "--to: no dataset writer named \"kitti\" (known: vprbench, gmberton, csv)");
  cv_expect_one_line_error(
      convert("--from " + (dir.path() / "nothing").string() + " --to vprbench --out " + out.string()),
      "dataset folder does not exist");
  cv_expect_one_line_error(convert("--from " + source.string() + " --to vprbench --out " + (source / "conv").string()),
                           "--out lies inside the source dataset");
  const CliResult gm = convert("--from " + source.string() + " --to gmberton --out " + out.string());
  cv_expect_one_line_error(gm, "cannot write the gmberton layout");
  EXPECT_NE(gm.err.find("has no coordinates"), std::string::npos) << gm.err;
  EXPECT_FALSE(fs::exists(out));
  fs::remove(source / "ref" / "3.png");
  cv_expect_one_line_error(convert("--from " + source.string() + " --to vprbench --out " + out.string()),
                           "image missing");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ConvertCommand, ForceReplacesAnEarlierConversion) {
  const fs::path source = cv_make_source(dir.path() / "src");
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(convert("--from " + source.string() + " --to csv --out " + out.string()).status, 0);
  cv_expect_one_line_error(convert("--from " + source.string() + " --to vprbench --out " + out.string()),
                           "--out is not empty");
  const CliResult r = convert("--from " + source.string() + " --to vprbench --force --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "database.txt"));
  EXPECT_TRUE(fs::exists(out / "ground_truth_new.npy"));
}

// A gmberton-layout set (UTM in the names) converted to the VPR-Bench template loads in
// numpy and evaluates to the same metrics. Runs once a layout named "gmberton" is in the table.
TEST_F(ConvertCommand, GmbertonSetConvertedEvaluatesToTheSameMetrics) {
  bool has_gmberton = false;
  for (const auto& layout : dataset_layouts()) has_gmberton = has_gmberton || layout.name == "gmberton";
  if (!has_gmberton) GTEST_SKIP() << "no dataset layout named gmberton in this build; skipping acceptance 3";
  const fs::path source = dir.path() / "gm";
  fs::create_directories(source / "database");
  fs::create_directories(source / "queries");
  // Refs 100 m apart along one UTM row; queries 5 m from refs 0, 2, 3 and 5, and one 50 m from refs 0 and 1
  // (no positive within 25 m: a new place).
  const auto name = [](double east) { return "@" + std::to_string(east) + "@4000000.00@17@T@36.1@-81.6@@@@@@@@.jpg"; };
  for (int j = 0; j < 6; ++j)
    cv::imwrite((source / "database" / name(500000.0 + 100 * j)).string(),
                cv::Mat(8, 8, CV_8UC3, cv::Scalar(40 * j, 20, 30)));
  for (const double east : {500005.0, 500050.0, 500205.0, 500305.0, 500505.0})
    cv::imwrite((source / "queries" / name(east)).string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(east - 5e5, 9, 9)));
  const Dataset original = load_dataset(source);
  ASSERT_EQ(original.layout, "gmberton");
  const fs::path out = dir.path() / "out";
  const CliResult r = convert("--from " + source.string() + " --to vprbench --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(load_dataset(out).ground_truth.refs, original.ground_truth.refs);
  if (std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") == 0) {
    const std::string command =
        "/usr/bin/python3 -c \"import numpy as np; a = np.load('" + (out / "ground_truth_new.npy").string() +
        "', allow_pickle=True); print(a.dtype, a.shape)\" > " + (dir.path() / "np.out").string() + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << testing::read_text(dir.path() / "np.out");
    EXPECT_EQ(testing::read_text(dir.path() / "np.out"), "object (5, 2)\n");
  }
  const fs::path scores = write_scores(dir.path() / "s.npy", 5, 6);
  for (const auto& [dataset, result] : {std::pair{source, "e1"}, std::pair{out, "e2"}}) {
    const CliResult e =
        run_cli("eval --no-report --dataset " + dataset.string() + " --technique precomputed:" + scores.string() +
                    " --out " + (dir.path() / result).string(),
                dir.path());
    ASSERT_EQ(e.status, 0) << e.err;
  }
  EXPECT_EQ(cv_metrics_of(dir.path() / "e1"), cv_metrics_of(dir.path() / "e2"));
}

TEST_F(ConvertCommand, FormatsListsEveryWriter) {
  const CliResult r = run_cli_with_stdout("formats", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto at = r.out.find("Dataset writers (vprbench convert --to NAME");
  ASSERT_NE(at, std::string::npos) << r.out;
  for (const auto& writer : dataset_writers())
    EXPECT_NE(r.out.find(writer.name + "\n    " + writer.description + "\n    writes: " + writer.writes + "\n", at),
              std::string::npos)
        << writer.name;
}

TEST_F(ConvertCommand, CorridorConvertedEvaluatesToTheSameMetrics) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  const fs::path out = dir.path() / "corridor";
  const CliResult r = convert("--from " + corridor.string() + " --to vprbench --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("111 queries, 111 refs"), std::string::npos) << r.out;
  for (const auto& [dataset, result] : {std::pair{corridor, "e1"}, std::pair{out, "e2"}}) {
    const CliResult e = run_cli(
        "eval --no-report --dataset " + dataset.string() + " --technique hog --out " + (dir.path() / result).string(),
        dir.path());
    ASSERT_EQ(e.status, 0) << e.err;
  }
  const auto m1 = cv_metrics_of(dir.path() / "e1"), m2 = cv_metrics_of(dir.path() / "e2");
  EXPECT_FALSE(m1.empty());
  EXPECT_EQ(m1, m2);
  std::printf("corridor and its vprbench-template conversion, hog: auc_pr %s, recall_at_n %s on both\n",
              m1.at("auc_pr").dump().c_str(), m1.at("recall_at_n").dump().c_str());
}

}  // namespace
}  // namespace vprbench
