// `vprbench export-predictions` through the real binary, on an evaluation whose rankings are worked out by hand
// from testing::write_scores (diagonal 1.0, elsewhere 0.1 * ((i + j) % 5)): hloc pairs, VPR-methods-evaluation's
// preds/<q>.txt, and the refused cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::run_cli;
using testing::run_cli_with_stdout;

void ep_expect_one_line_error(const CliResult& result, const std::string& must_contain) {
  EXPECT_EQ(result.status, 1) << result.err;
  EXPECT_NE(result.err.find(must_contain), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
}

class ExportPredictions : public ::testing::Test {
 protected:
  testing::TempDir dir;
  fs::path dataset, eval;
  void SetUp() override {
    dataset = testing::make_dataset(dir.path() / "ds", 4);
    const fs::path scores = testing::write_scores(dir.path() / "s.npy", 4, 4);
    eval = dir.path() / "eval";
    const CliResult r = run_cli("eval --no-report --dataset " + dataset.string() +
                                    " --technique precomputed:" + scores.string() + " --out " + eval.string(),
                                dir.path());
    ASSERT_EQ(r.status, 0) << r.err;
  }
  std::string technique() {
    // The technique's name as results.json has it.
    return nlohmann::json::parse(testing::read_text(eval / "results.json"))
        .at("runs")
        .at(0)
        .at("technique")
        .at("name")
        .get<std::string>();
  }
  CliResult run(const std::string& args) {
    return run_cli_with_stdout("export-predictions " + eval.string() + " --technique '" + technique() + "' " + args,
                               dir.path());
  }
};

TEST_F(ExportPredictions, PairsListTheTopKByNamesRelativeToTheDatasetRoot) {
  const fs::path pairs = dir.path() / "pairs.txt";
  const CliResult r = run("--top-k 2 --to pairs --out " + pairs.string());
  ASSERT_EQ(r.status, 0) << r.err;
  // Query rows of the scores: q0 (1, .1, .2, .3) -> 0, 3; q1 (.1, 1, .3, .4) -> 1, 3; q2 (.2, .3, 1, 0) -> 2, 1;
  // q3 (.3, .4, 0, 1) -> 3, 1.
  EXPECT_EQ(testing::read_text(pairs),
            "query/0.png ref/0.png\nquery/0.png ref/3.png\n"
            "query/1.png ref/1.png\nquery/1.png ref/3.png\n"
            "query/2.png ref/2.png\nquery/2.png ref/1.png\n"
            "query/3.png ref/3.png\nquery/3.png ref/1.png\n");
  EXPECT_NE(r.out.find("top 2 of 4 queries (8 predictions)"), std::string::npos) << r.out;
  EXPECT_NE(testing::read_text(dir.path() / "pairs.txt.json").find("\"vprbench-export-predictions\""),
            std::string::npos);
}

TEST_F(ExportPredictions, VprMethodsWritesOneFilePerQueryAsItsSavePredsDoes) {
  const fs::path out = dir.path() / "preds_out";
  const CliResult r = run("--top-k 2 --to vpr-methods --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string root = fs::absolute(dataset).lexically_normal().string();
  EXPECT_EQ(testing::read_text(out / "preds" / "002.txt"),
            "Query path:\n" + root + "/query/2.png\n\nPredictions paths:\n" + root + "/ref/2.png\n" + root +
                "/ref/1.png\n\nPositives paths:\n" + root + "/ref/2.png\n");
  EXPECT_TRUE(fs::exists(out / "preds" / "003.txt"));
  EXPECT_TRUE(fs::exists(out / "export_predictions.json"));
}

TEST_F(ExportPredictions, WithoutTopKEveryKeptRefIsExported) {
  const fs::path pairs = dir.path() / "all.txt";
  ASSERT_EQ(run("--to pairs --out " + pairs.string()).status, 0);
  const std::string text = testing::read_text(pairs);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 16);  // R = 4 refs kept for each of 4 queries
}

TEST_F(ExportPredictions, RefusedCasesAreOneLineEach) {
  ep_expect_one_line_error(run("--to hloc --out " + (dir.path() / "x").string()),
                           "--to: no predictions format named \"hloc\" (known: vpr-methods, pairs)");
  ep_expect_one_line_error(run_cli("export-predictions " + eval.string() + " --technique nope --to pairs --out " +
                                       (dir.path() / "x").string(),
                                   dir.path()),
                           "no technique \"nope\"");
  ep_expect_one_line_error(run("--dataset other --to pairs --out " + (dir.path() / "x").string()),
                           "did not run on dataset \"other\"");
  testing::write_text(dir.path() / "exists.txt", "keep");
  ep_expect_one_line_error(run("--to pairs --out " + (dir.path() / "exists.txt").string()), "--out exists");
  EXPECT_EQ(testing::read_text(dir.path() / "exists.txt"), "keep");
  ASSERT_EQ(run("--to pairs --force --out " + (dir.path() / "exists.txt").string()).status, 0);

  // An evaluation that kept only the top 1 cannot give the top 3.
  const fs::path eval1 = dir.path() / "eval1";
  ASSERT_EQ(run_cli("eval --no-report --top-k 1 --dataset " + dataset.string() +
                        " --technique precomputed:" + (dir.path() / "s.npy").string() + " --out " + eval1.string(),
                    dir.path())
                .status,
            0);
  eval = eval1;
  ep_expect_one_line_error(run("--top-k 3 --to pairs --out " + (dir.path() / "y").string()),
                           "holds the top 1 refs per query, fewer than --top-k 3");
}

}  // namespace
}  // namespace vprbench
