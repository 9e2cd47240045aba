// --search through the real CLI: a Faiss Flat index on planted descriptors gives the exact search's R@N and says so
// in results.json (the oracle: the exact run on the same folder, and the planted matches); bad values are one line.
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vprbench/io/npy.h"
#include "vprbench/results/results_json.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;

// 6 queries, 40 refs, 8-d: query q is ref 5q exactly (cosine 1), so every R@N is 1 for an exact search.
fs::path planted_descriptors(const fs::path& root) {
  std::vector<float> refs(40 * 8), queries(6 * 8);
  std::mt19937 rng(3);
  std::normal_distribution<float> normal;
  for (float& v : refs) v = normal(rng);  // Gaussian rows: no two refs tie
  for (std::size_t q = 0; q < 6; ++q)
    for (std::size_t k = 0; k < 8; ++k) queries[q * 8 + k] = refs[(5 * q) * 8 + k];
  write_npy(root / "desc" / "query.npy", queries.data(), {6, 8});
  write_npy(root / "desc" / "ref.npy", refs.data(), {40, 8});
  std::string gt = "query,refs\n";
  for (int q = 0; q < 6; ++q) gt += std::to_string(q) + "," + std::to_string(5 * q) + "\n";
  testing::write_text(root / "data" / "ground_truth.csv", gt);
  return root;
}

TEST(EvalSearchCli, FaissFlatEqualsExactAndIsRecorded) {
  testing::TempDir dir;
  const fs::path root = planted_descriptors(dir.path());
  const std::string common = "eval --dataset " + (root / "data").string() +
                             " --technique precomputed:" + (root / "desc").string() +
                             " --bootstrap 0 --no-report --recall-at 1,5 --out ";
  const auto exact = run_cli(common + (root / "exact").string(), dir.path());
  ASSERT_EQ(exact.status, 0) << exact.err;
  const auto flat = run_cli(common + (root / "flat").string() + " --search faiss:Flat", dir.path());
  ASSERT_EQ(flat.status, 0) << flat.err;
  const auto a = results::read_results_json(root / "exact" / "results.json");
  const auto b = results::read_results_json(root / "flat" / "results.json");
  EXPECT_TRUE(a.runs[0].search.exact());
  EXPECT_EQ(b.runs[0].search.backend, "faiss");
  EXPECT_EQ(b.runs[0].search.factory, "Flat");
  EXPECT_EQ(b.runs[0].search.metric, "inner product");
  EXPECT_EQ(b.runs[0].search.top_k, 5u);
  for (const int n : {1, 5}) {
    EXPECT_EQ(*a.runs[0].metrics.recall_at_n.at(n).value, 1.0);
    EXPECT_EQ(*b.runs[0].metrics.recall_at_n.at(n).value, 1.0);
  }
  EXPECT_FALSE(b.runs[0].metrics.map.value);  // needs every rank
  EXPECT_TRUE(a.runs[0].metrics.map.value);
}

TEST(EvalSearchCli, BadBackendsAreOneLineErrors) {
  testing::TempDir dir;
  const fs::path root = planted_descriptors(dir.path());
  const std::string common = "eval --dataset " + (root / "data").string() +
                             " --technique precomputed:" + (root / "desc").string() + " --no-report --out " +
                             (root / "o").string();
  const auto syntax = run_cli(common + " --search fast", dir.path());
  EXPECT_NE(syntax.status, 0);
  EXPECT_NE(syntax.err.find("--search 'fast': expected exact or faiss:"), std::string::npos) << syntax.err;
  const auto bootstrap = run_cli(common + " --search faiss:Flat", dir.path());
  EXPECT_NE(bootstrap.status, 0);
  EXPECT_NE(bootstrap.err.find("give --bootstrap 0"), std::string::npos) << bootstrap.err;
  const auto save = run_cli(common + " --bootstrap 0 --save-scores --search faiss:Flat", dir.path());
  EXPECT_NE(save.err.find("--save-scores needs --search exact"), std::string::npos) << save.err;
}

}  // namespace
}  // namespace vprbench
