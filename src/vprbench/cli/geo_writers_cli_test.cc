// Through the real binary: `convert --to gmberton` from a GPS CSV set and from a gmberton set
// (names written in gmberton's format, the converted set evaluating to the source's metrics), and `eval
// --database DIR --queries DIR` on two loose folders. Oracles: names worked out by hand from GeographicLib's
// Baghdad example, and metrics of the source evaluated by the same binary on the same scores.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "vprbench/dataset/dataset.h"
#include "vprbench/testing/blank_png.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::run_cli;
using testing::write_scores;
using testing::write_text;

nlohmann::json gw_results(const fs::path& out) {
  std::ifstream in(out / "results.json");
  return nlohmann::json::parse(in);
}

std::vector<std::string> gw_names_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& item : fs::directory_iterator(folder)) names.push_back(item.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

CliResult gw_eval(const std::string& dataset_args, const fs::path& scores, const fs::path& out,
                  const fs::path& scratch) {
  return run_cli(
      "eval --no-report " + dataset_args + " --technique precomputed:" + scores.string() + " --out " + out.string(),
      scratch);
}

// Six refs and five queries near Baghdad (33.3 N, 44.4 E: 38N 444140.54 3684706.36 in GeographicLib's example),
// each 0.0002 degrees of longitude (18.6 m) east of the one before, so that gmberton's sorted names keep the
// CSV order and precomputed scores stay aligned. Query j sits at ref j's longitude + 0.0001 (9.3 m: ref j and
// j+1 within 25 m), query 4 far east (no positive).
fs::path gw_make_gps_set(const fs::path& root) {
  std::string db = "name,lat,lon,heading\n", q = "name,lat,lon\n";
  for (int j = 0; j < 6; ++j) {
    const std::string name = std::string("r").append(std::to_string(j)).append(".png");
    char line[128];
    std::snprintf(line, sizeof line, "%s,33.3,%.4f%s\n", name.c_str(), 44.4 + 0.0002 * j, j == 0 ? ",10" : "");
    db += line;
    fs::create_directories(root / "database");
    testing::write_blank_png(root / "database" / name, 4, 4);
  }
  for (int j = 0; j < 5; ++j) {
    const std::string name = std::string("q").append(std::to_string(j)).append(".png");
    char line[128];
    std::snprintf(line, sizeof line, "%s,33.3,%.4f\n", name.c_str(), j == 4 ? 44.5 : 44.4001 + 0.0002 * j);
    q += line;
    fs::create_directories(root / "queries");
    testing::write_blank_png(root / "queries" / name, 4, 4);
  }
  write_text(root / "database.csv", db);
  write_text(root / "queries.csv", q);
  return root;
}

TEST(GmbertonWriter, GpsCsvSetWrittenInGmbertonsNamesEvaluatesTheSame) {
  testing::TempDir dir;
  const fs::path source = gw_make_gps_set(dir.path() / "gps");
  const fs::path out = dir.path() / "gm";
  const CliResult c = run_cli("convert --from " + source.string() + " --to gmberton --out " + out.string(), dir.path());
  ASSERT_EQ(c.status, 0) << c.err;
  const auto refs = gw_names_in(out / "database");
  ASSERT_EQ(refs.size(), 6u);
  // Ref 0 is the example point, heading 10, kept as a .png; the names' order is the CSV's.
  EXPECT_EQ(refs[0], "@0444140.54@3684706.36@38@S@033.30000@0044.40000@@@010@@@@@@.png");
  EXPECT_TRUE(fs::is_symlink(out / "database" / refs[0]));
  EXPECT_EQ(fs::read_symlink(out / "database" / refs[0]), fs::absolute(source / "database" / "r0.png"));
  EXPECT_EQ(gw_names_in(out / "queries").size(), 5u);
  EXPECT_TRUE(fs::exists(out / "convert.json"));

  const Dataset a = load_dataset(source), b = load_dataset(out);
  EXPECT_EQ(b.layout, "gmberton");
  EXPECT_EQ(a.ground_truth.refs, (std::vector<std::vector<int>>{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {}}));
  EXPECT_EQ(b.ground_truth.refs, a.ground_truth.refs);
  const fs::path scores = write_scores(dir.path() / "s.npy", 5, 6);
  ASSERT_EQ(gw_eval("--dataset " + source.string(), scores, dir.path() / "e1", dir.path()).status, 0);
  ASSERT_EQ(gw_eval("--dataset " + out.string(), scores, dir.path() / "e2", dir.path()).status, 0);
  EXPECT_EQ(gw_results(dir.path() / "e1")["runs"][0]["metrics"], gw_results(dir.path() / "e2")["runs"][0]["metrics"]);
}

TEST(GmbertonWriter, GmbertonToGmbertonKeepsTheNamesAndTheMetrics) {
  testing::TempDir dir;
  const fs::path source = dir.path() / "src";
  const std::vector<std::string> db = {"@0585100.00@4477300.75@17@T@040.44366@-0079.99519@@@090@@@@@@.jpg",
                                       "@0585110.00@4477300.75@17@T@040.44366@-0079.99507@@@@@@@@@.jpg",
                                       "@0585400.25@4477300.75@@@@@@@@@@@@@.png"};
  const std::vector<std::string> q = {"@0585104.00@4477301.00@17@T@040.44367@-0079.99514@@@271@@@@@@.jpg",
                                      "@0585399.99@4477300.00@@@@@@@@@@@@@.jpg"};
  for (const auto& n : db) {
    fs::create_directories(source / "database");
    testing::write_blank_png(source / "database" / n, 4, 4);
  }
  for (const auto& n : q) {
    fs::create_directories(source / "queries");
    testing::write_blank_png(source / "queries" / n, 4, 4);
  }
  const fs::path out = dir.path() / "out";
  const CliResult c =
      run_cli("convert --copy --from " + source.string() + " --to gmberton --out " + out.string(), dir.path());
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(gw_names_in(out / "database"), gw_names_in(source / "database"));
  EXPECT_EQ(gw_names_in(out / "queries"), gw_names_in(source / "queries"));
  EXPECT_FALSE(fs::is_symlink(out / "database" / db[0]));  // --copy
  const fs::path scores = write_scores(dir.path() / "s.npy", 2, 3);
  ASSERT_EQ(gw_eval("--dataset " + source.string(), scores, dir.path() / "e1", dir.path()).status, 0);
  ASSERT_EQ(gw_eval("--dataset " + out.string(), scores, dir.path() / "e2", dir.path()).status, 0);
  EXPECT_EQ(gw_results(dir.path() / "e1")["runs"][0]["metrics"], gw_results(dir.path() / "e2")["runs"][0]["metrics"]);
}

TEST(GmbertonWriter, TwoImagesAtOnePlaceKeepTheirOwnNames) {
  testing::TempDir dir;
  const fs::path source = dir.path() / "src";
  fs::create_directories(source / "database" / "a");
  fs::create_directories(source / "database" / "b");
  fs::create_directories(source / "queries");
  testing::write_blank_png(source / "database" / "a" / "@0000010.00@0000020.00@.png", 4, 4);
  testing::write_blank_png(source / "database" / "b" / "@0000010.00@0000020.00@.png", 4, 4);
  testing::write_blank_png(source / "queries" / "@0000011.00@0000020.00@.png", 4, 4);
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(run_cli("convert --from " + source.string() + " --to gmberton --out " + out.string(), dir.path()).status,
            0);
  EXPECT_EQ(gw_names_in(out / "database"),
            (std::vector<std::string>{"@0000010.00@0000020.00@@@@@@@@@@@@@.png",
                                      "@0000010.00@0000020.00@@@@@@@@@@@@vprbench1@.png"}));
  EXPECT_EQ(load_dataset(out).ground_truth.refs, (std::vector<std::vector<int>>{{0, 1}}));
}

TEST(LooseFolders, EvalReadsTwoFoldersAsOneDataset) {
  testing::TempDir dir;
  const fs::path set = dir.path() / "city";
  const auto put = [&](const fs::path& folder, const std::string& name) {
    fs::create_directories(folder);
    testing::write_blank_png(folder / name, 4, 4);
  };
  put(set / "db", "@0400000.00@5000000.00@.png");
  put(set / "db", "@0400100.00@5000000.00@.png");
  put(set / "qs", "@0400010.00@5000000.00@.png");
  put(set / "qs", "@0400095.00@5000000.00@.png");
  put(set / "qs", "@0401000.00@5000000.00@.png");
  // The same images as a gmberton dataset folder.
  const fs::path folder = dir.path() / "folder";
  fs::create_directories(folder);
  fs::create_directory_symlink(set / "db", folder / "database");
  fs::create_directory_symlink(set / "qs", folder / "queries");
  const fs::path scores = write_scores(dir.path() / "s.npy", 3, 2);
  const std::string loose = "--database " + (set / "db").string() + " --queries " + (set / "qs").string();
  const CliResult r = gw_eval(loose, scores, dir.path() / "e1", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(gw_eval("--dataset " + folder.string(), scores, dir.path() / "e2", dir.path()).status, 0);
  const auto loose_results = gw_results(dir.path() / "e1");
  EXPECT_EQ(loose_results["runs"][0]["metrics"], gw_results(dir.path() / "e2")["runs"][0]["metrics"]);
  EXPECT_EQ(loose_results["runs"][0]["dataset"]["name"], "city");
  EXPECT_EQ(loose_results["runs"][0]["dataset"]["path"], fs::absolute(set).lexically_normal().string());
  EXPECT_NE(
      loose_results["runs"][0]["notes"].dump().find("read from the loose folders --database " + (set / "db").string() +
                                                    " --queries " + (set / "qs").string()),
      std::string::npos)
      << loose_results["runs"][0]["notes"].dump();

  // Errors: one of the two alone, a missing folder, mixed with --dataset, neither.
  const auto expect_error = [&](const std::string& args, int status, const std::string& part) {
    const CliResult e = gw_eval(args, scores, dir.path() / "bad", dir.path());
    EXPECT_EQ(e.status, status) << args << "\n" << e.err;
    EXPECT_NE(e.err.find(part), std::string::npos) << args << "\n" << e.err;
  };
  expect_error("--database " + (set / "db").string(), 2, "--database requires --queries");
  expect_error("--queries " + (set / "qs").string(), 2, "--queries requires --database");
  expect_error("--database " + (set / "none").string() + " --queries " + (set / "qs").string(), 1,
               "--database: " + (set / "none").string() + ": folder does not exist");
  expect_error(loose + " --dataset " + folder.string(), 2, "excludes");
  expect_error("", 2, "--dataset is required (or --database with --queries)");
  expect_error(loose + " --format msls", 1, "--format: msls cannot read --database/--queries");
}

}  // namespace
}  // namespace vprbench
