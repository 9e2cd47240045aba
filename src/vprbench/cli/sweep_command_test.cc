// `vprbench sweep` through the real binary on a tiny synthetic dataset: HOG's descriptor size per cell value
// against the HOG formula worked by hand; --resume after an interruption runs only the missing value, --append
// only the new one; the report has the sweep's section; bad parameters fail before any run.
#include <fstream>

#include <signal.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vprbench/results/sweep_csv.h"
#include "vprbench/results/sweep_json.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

std::size_t count_of(const std::string& text, const std::string& piece) {
  std::size_t n = 0;
  for (auto at = text.find(piece); at != std::string::npos; at = text.find(piece, at + 1)) ++n;
  return n;
}

// The HOG descriptor of a 512 x 512 window, block 32, stride 8 (the default), 9 bins, float32, by hand:
// (512 - 32) / 8 + 1 = 61 block positions per side, so 61 x 61 = 3721 blocks; a block holds (32 / cell)^2 cells.
constexpr std::size_t kBlocks = 61 * 61;
constexpr std::size_t kBytesCell16 = kBlocks * 4 * 9 * 4;  // 535,824
constexpr std::size_t kBytesCell32 = kBlocks * 1 * 9 * 4;  // 133,956
constexpr std::size_t kBytesCell8 = kBlocks * 16 * 9 * 4;  // 2,143,296

TEST(SweepCommand, HogCellSweepResumeAndAppend) {
  testing::TempDir dir;
  const fs::path dataset = testing::make_dataset(dir.path() / "ds", 3);
  const fs::path out = dir.path() / "out";
  const std::string base = "sweep --dataset " + dataset.string() + " --technique hog:block=32 --threads 1 --out " +
                           out.string() + " --param cell=";
  const auto r = run_cli(base + "16,32", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;

  const auto sweep = results::read_sweep_json(out / "sweep.json");
  EXPECT_EQ(sweep.technique, "hog:block=32");
  EXPECT_EQ(sweep.parameters, std::vector<std::string>{"cell"});
  ASSERT_EQ(sweep.points.size(), 2u);
  EXPECT_EQ(sweep.points[0].values, std::vector<std::string>{"16"});
  EXPECT_EQ(sweep.points[0].run, "hog cell=16");
  EXPECT_EQ(sweep.points[0].bytes, kBytesCell16);
  EXPECT_EQ(sweep.points[0].dims, kBytesCell16 / 4);
  EXPECT_EQ(sweep.points[0].dtype, "float32");
  EXPECT_EQ(sweep.points[1].run, "hog cell=32");
  EXPECT_EQ(sweep.points[1].bytes, kBytesCell32);
  for (const auto& p : sweep.points) {
    ASSERT_EQ(p.metrics.size(), 2u);  // AUC-PR, R@1
    EXPECT_TRUE(p.metrics[0] && *p.metrics[0] >= 0 && *p.metrics[0] <= 1);
    EXPECT_TRUE(p.encode_s && *p.encode_s > 0);
    EXPECT_TRUE(p.match_s && *p.match_s > 0);
  }
  // The runs are normal eval runs, named after their value, with the spec they were made with.
  const auto results = read_json(out / "results.json");
  ASSERT_EQ(results["runs"].size(), 2u);
  EXPECT_EQ(results["runs"][1]["technique"]["name"], "hog cell=32");
  EXPECT_NE(results["runs"][1]["technique"]["spec"].get<std::string>().find("cell=32"), std::string::npos);
  EXPECT_EQ(sweep.points[1].metrics[0], results["runs"][1]["metrics"]["auc_pr"].get<double>());
  const auto csv = results::read_sweep_csv(out / "sweep.csv");
  ASSERT_EQ(csv.points.size(), 2u);
  EXPECT_EQ(csv.points[1].bytes, kBytesCell32);
  // The report: the eval's sections and the sweep's, with its figure.
  std::ifstream html_in(out / "report.html");
  const std::string html((std::istreambuf_iterator<char>(html_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("id=\"sweep\""), std::string::npos);
  EXPECT_NE(html.find("hog cell=32"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "figures" / "sweep_accuracy_bytes.png"));
  EXPECT_TRUE(fs::exists(out / "figures" / "sweep_accuracy_bytes.svg"));

  // An interruption after the first value: results.json holds it alone, incomplete, and no sweep.json yet.
  const double encode16 = results["runs"][0]["timing"]["encode_s_per_image"].get<double>();
  auto interrupted = results;
  interrupted["runs"].erase(1);
  interrupted["complete"] = false;
  std::ofstream(out / "results.json") << interrupted.dump();
  fs::remove(out / "sweep.json");
  const auto resumed = run_cli(base + "16,32 --resume", dir.path());
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(count_of(resumed.err, " x hog cell=32:"), 1u) << resumed.err;
  EXPECT_EQ(count_of(resumed.err, " x hog cell=16:"), 0u) << resumed.err;  // not run again
  const auto after_resume = read_json(out / "results.json");
  ASSERT_EQ(after_resume["runs"].size(), 2u);
  EXPECT_EQ(after_resume["complete"], true);
  EXPECT_EQ(after_resume["runs"][0]["timing"]["encode_s_per_image"].get<double>(), encode16);  // the same run
  EXPECT_EQ(results::read_sweep_json(out / "sweep.json").points.size(), 2u);

  // --append of a new value runs only that one and adds it after the others.
  const double encode32 = after_resume["runs"][1]["timing"]["encode_s_per_image"].get<double>();
  const auto appended = run_cli(base + "8 --append", dir.path());
  ASSERT_EQ(appended.status, 0) << appended.err;
  EXPECT_EQ(count_of(appended.err, " x hog cell="), 1u) << appended.err;
  EXPECT_EQ(count_of(appended.err, " x hog cell=8:"), 1u) << appended.err;
  const auto after_append = read_json(out / "results.json");
  ASSERT_EQ(after_append["runs"].size(), 3u);
  EXPECT_EQ(after_append["runs"][0]["timing"]["encode_s_per_image"].get<double>(), encode16);
  EXPECT_EQ(after_append["runs"][1]["timing"]["encode_s_per_image"].get<double>(), encode32);
  const auto swept = results::read_sweep_json(out / "sweep.json");
  ASSERT_EQ(swept.points.size(), 3u);
  EXPECT_EQ(swept.points[0].run, "hog cell=16");
  EXPECT_EQ(swept.points[1].run, "hog cell=32");
  EXPECT_EQ(swept.points[2].run, "hog cell=8");
  EXPECT_EQ(swept.points[2].bytes, kBytesCell8);

  // An append onto this folder that sweeps another parameter is refused before any run.
  const auto other = run_cli("sweep --dataset " + dataset.string() + " --technique hog:block=32 --out " + out.string() +
                                 " --param bins=4 --append",
                             dir.path());
  EXPECT_EQ(other.status, 1);
  EXPECT_NE(other.err.find("sweep.json: a sweep of cell of 'hog:block=32', not of bins of 'hog:block=32'"),
            std::string::npos)
      << other.err;
  EXPECT_EQ(read_json(out / "results.json")["runs"].size(), 3u);
}

// SIGTERM during the sweep's second value (CoHOG on corridor takes about a second a value here) records the first
// (results.json complete: false) and exits 143; --resume runs only what is missing and gives what an uninterrupted
// sweep gives (times and provenance left out).
TEST(SweepCommand, InterruptedSweepRecordsWhatCompletedAndResumes) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  testing::TempDir dir;
  const auto command = [&](const fs::path& to) {
    return "sweep --dataset " + corridor.string() + " --technique cohog --param et=0.3,0.4,0.5,0.6 --no-report --out " +
           to.string();
  };
  const fs::path out = dir.path() / "out";
  const pid_t pid = testing::spawn_cli(command(out), dir.path() / "interrupted.err");
  const int status = testing::interrupt_when(
      pid, [&] { return fs::exists(out / "results.json") && read_json(out / "results.json")["runs"].size() == 1; },
      SIGTERM);
  const std::string err = testing::read_text(dir.path() / "interrupted.err");
  ASSERT_EQ(status, 128 + SIGTERM) << err;
  const auto partial = read_json(out / "results.json");
  EXPECT_FALSE(partial["complete"].get<bool>());
  EXPECT_FALSE(fs::exists(out / "sweep.json"));

  const auto resumed = run_cli(command(out) + " --resume", dir.path());
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(count_of(resumed.err, " x cohog et=0.3:"), 0u) << resumed.err;  // not run again
  const fs::path whole = dir.path() / "whole";
  ASSERT_EQ(run_cli(command(whole), dir.path()).status, 0);
  // What depends on when and how fast the runs were made is left out; every other byte is the same.
  const auto comparable = [](nlohmann::json j) {
    for (const char* key : {"created_utc", "command", "machine"}) j.erase(key);
    for (auto& entry : j.contains("runs") ? j["runs"] : j["points"]) {
      entry.erase("timing");
      for (const char* key : {"encode_s_per_image", "match_s_per_pair"}) entry.erase(key);
      if (entry.contains("metrics"))
        for (const char* key : {"pcu", "rmf", "tmf"}) entry["metrics"].erase(key);  // from the times
    }
    return j.dump(1);
  };
  EXPECT_EQ(comparable(read_json(out / "results.json")), comparable(read_json(whole / "results.json")));
  EXPECT_EQ(comparable(read_json(out / "sweep.json")), comparable(read_json(whole / "sweep.json")));
  std::size_t csvs = 0;
  for (const auto& entry : fs::recursive_directory_iterator(whole / "per_query")) {
    if (!entry.is_regular_file()) continue;
    ++csvs;
    EXPECT_EQ(testing::read_text(out / fs::relative(entry.path(), whole)), testing::read_text(entry.path()))
        << entry.path();
  }
  EXPECT_EQ(csvs, 4u);
}

TEST(SweepCommand, BadParametersFailBeforeAnyRun) {
  testing::TempDir dir;
  const fs::path dataset = testing::make_dataset(dir.path() / "ds", 3);
  const auto sweep = [&](const std::string& technique, const std::string& params, const std::string& out) {
    return run_cli("sweep --dataset " + dataset.string() + " --technique " + technique + " " + params + " --out " +
                       (dir.path() / out).string(),
                   dir.path());
  };
  const auto last_line = [](const std::string& err) {
    std::string line = err.substr(0, err.find_last_not_of('\n') + 1);
    return line.substr(line.find_last_of('\n') + 1);
  };
  auto r = sweep("hog", "--param cel=8,16", "a");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(
      last_line(r.err),
      "vprbench: error: --param cel: hog has no parameter 'cel' (its parameters: size, block, stride, cell, bins)");
  // cell=32 does not divide the default block of 16: hog's own message, and nothing run or written.
  r = sweep("hog", "--param cell=8,16,32", "b");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(last_line(r.err), "vprbench: error: hog: block (16) must be a multiple of cell (32)");
  EXPECT_EQ(r.err.find(" x hog cell=8"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "b" / "results.json"));
  r = sweep("hog", "--param cell=8,16 --param block=16", "c");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--param block: 1 values, but --param cell has 2"), std::string::npos) << r.err;
  r = sweep("hog", "--param cell", "d");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--param 'cell': expected NAME=V1,V2,..."), std::string::npos) << r.err;
  r = sweep("hog", "", "e");  // --param is required: a usage error
  EXPECT_EQ(r.status, 2);
}

}  // namespace
}  // namespace vprbench
