// `vprbench demo` end to end through the real binary: it must need nothing from shared/, write the
// dataset, the results and the invariance analysis where it says, and score the synthetic route well above
// chance.
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;

TEST(DemoCommand, RunsEndToEndAndReportsWhereResultsAre) {
  testing::TempDir dir;
  const fs::path out = dir.path() / "demo";
  const fs::path stdout_file = dir.path() / "stdout.txt";
  const std::string command = "VPRBENCH_SHARED=/nonexistent " + testing::vprbench_binary() + " demo --out " +
                              out.string() + " > " + stdout_file.string() + " 2> " +
                              (dir.path() / "stderr.txt").string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(stdout_file);
  std::stringstream printed;
  printed << in.rdbuf();
  EXPECT_NE(printed.str().find((out / "results" / "results.json").string()), std::string::npos) << printed.str();

  EXPECT_TRUE(fs::exists(out / "synthetic_route" / "query" / "39.png"));
  EXPECT_TRUE(fs::exists(out / "synthetic_route" / "ref" / "0.png"));
  EXPECT_TRUE(fs::exists(out / "synthetic_route" / "ground_truth.csv"));
  std::ifstream results_file(out / "results" / "results.json");
  const auto results = nlohmann::json::parse(results_file);
  ASSERT_EQ(results.at("runs").size(), 2u);
  for (const auto& run : results.at("runs")) {
    const double recall1 = run.at("metrics").at("accuracy").get<double>();
    // Chance is about 3/40 (three refs match each query); hog and cohog both do far better.
    EXPECT_GT(recall1, 0.5) << run.at("technique").at("name");
  }

  // The invariance section: a variation set beside the dataset, invariance.json beside results.json, and
  // one report holding both.
  EXPECT_TRUE(fs::exists(out / "variations" / "layout.json"));
  EXPECT_NE(printed.str().find((out / "results" / "invariance.json").string()), std::string::npos) << printed.str();
  ASSERT_TRUE(fs::exists(out / "results" / "invariance.json"));
  std::ifstream invariance_file(out / "results" / "invariance.json");
  const auto invariance = nlohmann::json::parse(invariance_file);
  ASSERT_EQ(invariance.at("runs").size(), 2u);
  for (const auto& run : invariance.at("runs")) {
    const auto& axes = run.at("axes");
    ASSERT_EQ(axes.size(), 4u) << run.at("technique").at("name");
    for (const auto& axis : axes) {
      // Every axis starts at its zero variation, whose same-place image is the keyframe's photograph itself:
      // divided by the keyframe's self-score it is 1 by construction.
      const auto& first = axis.at("points").at(0);
      EXPECT_EQ(first.at("value").get<double>(), 0.0) << axis.at("axis");
      EXPECT_DOUBLE_EQ(first.at("same").get<double>(), 1.0) << run.at("technique").at("name") << " " << axis.at("axis");
    }
  }
  std::ifstream report_file(out / "results" / "report.html");
  std::stringstream report;
  report << report_file.rdbuf();
  EXPECT_NE(report.str().find("id=\"invariance\""), std::string::npos);
  EXPECT_NE(report.str().find("id=\"leaderboards\""), std::string::npos);

  // A second run into the same, now non-empty, folder is refused with one line.
  const std::string again = testing::vprbench_binary() + " demo --out " + out.string() + " > /dev/null 2> " +
                            (dir.path() / "again.txt").string();
  EXPECT_NE(std::system(again.c_str()), 0);
  std::ifstream err(dir.path() / "again.txt");
  std::stringstream message;
  message << err.rdbuf();
  EXPECT_NE(message.str().find("not an empty folder"), std::string::npos) << message.str();
}

}  // namespace
}  // namespace vprbench
