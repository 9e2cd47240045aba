// `vprbench compare` and the statistics of `vprbench eval`, through the real binary: the pair's numbers equal
// the ones eval stored in results.json, --bootstrap 0 turns the statistics off, and bad input gets one line.
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vprbench/io/npy.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A q x q matrix: query i's best ref is i when right(i), else (i + 1) % q; confidences vary with i.
template <class Right>
fs::path compare_scores(const fs::path& file, std::size_t q, Right right) {
  std::vector<double> values(q * q, 0.05);
  for (std::size_t i = 0; i < q; ++i)
    values[i * q + (right(i) ? i : (i + 1) % q)] =
        0.3 + 0.6 * static_cast<double>((i * 7) % q) / static_cast<double>(q);
  write_npy(file, values.data(), {q, q});
  return file;
}

class Compare : public ::testing::Test {
 protected:
  testing::TempDir dir;
  fs::path dataset = testing::make_dataset(dir.path() / "ds", 30, /*with_images=*/false);
  fs::path out = dir.path() / "out";
  fs::path a = compare_scores(dir.path() / "A.npy", 30, [](std::size_t i) { return i % 4 != 0; });
  fs::path b = compare_scores(dir.path() / "B.npy", 30, [](std::size_t i) { return i % 2 == 0; });

  std::string eval_args(const std::string& extra) const {
    return "eval --dataset " + dataset.string() + " --technique precomputed:" + a.string() +
           ",name=A --technique precomputed:" + b.string() + ",name=B --out " + out.string() + " --no-report " + extra;
  }
};

TEST_F(Compare, ThePairEqualsWhatEvalStoredAndSaysHowItWasMade) {
  ASSERT_EQ(testing::run_cli(eval_args("--bootstrap 300 --seed 5"), dir.path()).status, 0);
  std::ifstream in(out / "results.json");
  const json doc = json::parse(in);
  ASSERT_TRUE(doc.contains("statistics"));
  EXPECT_EQ(doc["statistics"]["replicates"], 300);
  EXPECT_EQ(doc["statistics"]["seed"], 5);
  const json& ds = doc["statistics"]["datasets"][0];
  EXPECT_EQ(ds["block_length"], 4);  // ceil(30^(1/3)) = ceil(3.1)
  ASSERT_EQ(ds["mcnemar"].size(), 1u);
  // A right on 22 queries (all but 0, 4, ..., 28), B on the 15 even ones: A-only = odd queries = 15,
  // B-only = even multiples of 4 = 0, 4, ..., 28 = 8.
  EXPECT_EQ(ds["mcnemar"][0]["a_only"], 15);
  EXPECT_EQ(ds["mcnemar"][0]["b_only"], 8);
  for (const auto& run : doc["runs"]) ASSERT_TRUE(run.contains("intervals")) << run["technique"]["name"];

  const auto result =
      testing::run_cli_with_stdout("compare " + out.string() + " --a A --b B --bootstrap 300 --seed 5", dir.path());
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("ds: A against B on the same 30 queries; moving-block bootstrap, L = 4, 300 replicates, "
                            "seed 5, 95% intervals"),
            std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("15 queries right only for A, 8 only for B"), std::string::npos) << result.out;
  // The AUC-PR difference and its p, as eval stored them (same seed, same draws).
  for (const auto& t : ds["paired"]) {
    if (t["metric"] != "auc_pr") continue;
    char expected[96];
    std::snprintf(expected, sizeof expected, "%+.3f", t["difference"].get<double>());
    const std::size_t line = result.out.find("AUC-PR");
    ASSERT_NE(line, std::string::npos);
    const std::string row = result.out.substr(line, result.out.find('\n', line) - line);
    EXPECT_NE(row.find(expected), std::string::npos) << row;
    std::snprintf(expected, sizeof expected, "%.3f", t["p_value"].get<double>());
    if (t["p_value"].get<double>() >= 0.001) {
      EXPECT_NE(row.find(expected), std::string::npos) << row;
    }
  }
}

TEST_F(Compare, BootstrapZeroTurnsTheStatisticsOff) {
  ASSERT_EQ(testing::run_cli(eval_args("--bootstrap 0"), dir.path()).status, 0);
  std::ifstream in(out / "results.json");
  const json doc = json::parse(in);
  EXPECT_FALSE(doc.contains("statistics"));
  for (const auto& run : doc["runs"]) EXPECT_FALSE(run.contains("intervals"));
}

TEST_F(Compare, BadInputGetsOneLine) {
  ASSERT_EQ(testing::run_cli(eval_args("--bootstrap 50"), dir.path()).status, 0);
  const auto unknown = testing::run_cli("compare " + out.string() + " --a A --b Z", dir.path());
  EXPECT_EQ(unknown.status, 1);
  EXPECT_NE(unknown.err.find((out / "results.json").string() + ": no technique \"Z\" (it has: A, B)"),
            std::string::npos)
      << unknown.err;
  const auto same = testing::run_cli("compare " + out.string() + " --a A --b A", dir.path());
  EXPECT_EQ(same.status, 1);
  EXPECT_NE(same.err.find("--a and --b name the same technique \"A\""), std::string::npos) << same.err;
  const auto block = testing::run_cli("compare " + out.string() + " --a A --b B --block-length 0", dir.path());
  EXPECT_EQ(block.status, 1);
  EXPECT_NE(block.err.find("--block-length: expected auto or a positive number of queries, got '0'"), std::string::npos)
      << block.err;
  const auto confidence = testing::run_cli(eval_args("--confidence 1.5 --resume"), dir.path());
  EXPECT_NE(confidence.status, 0);
  EXPECT_NE(confidence.err.find("--confidence: must be in (0, 1)"), std::string::npos) << confidence.err;
  const auto missing = testing::run_cli("compare " + (dir.path() / "nowhere").string() + " --a A --b B", dir.path());
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("results.json: cannot open"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace vprbench
