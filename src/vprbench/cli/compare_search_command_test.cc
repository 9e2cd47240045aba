// `vprbench compare-search` through the real binary: an exact eval and a faiss:Flat eval of the same planted
// descriptors (query i is ref i for i < 30 and ref i + 1 otherwise, so R@1 = 30/40 under both; R@5 depends on the
// random refs, but a Flat index finds what the exact search finds), the table and CSV, and bad input in one line.
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "vprbench/io/npy.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;

class CompareSearch : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(descriptors);
    std::mt19937 rng(3);
    std::normal_distribution<float> normal;
    std::vector<float> refs(40 * 16), queries(40 * 16);
    for (float& v : refs) v = normal(rng);
    for (int i = 0; i < 40; ++i) {
      const int source = i < 30 ? i : (i + 1) % 40;
      std::copy(refs.begin() + source * 16, refs.begin() + (source + 1) * 16, queries.begin() + i * 16);
    }
    write_npy(descriptors / "query.npy", queries.data(), {40, 16});
    write_npy(descriptors / "ref.npy", refs.data(), {40, 16});
  }
  std::string eval(const fs::path& out, const std::string& extra, const std::string& technique = "") const {
    return "eval --dataset " + dataset.string() +
           " --technique precomputed:" + (technique.empty() ? descriptors.string() : technique) + " --out " +
           out.string() + " --no-report --bootstrap 0 --recall-at 1,5 " + extra;
  }
  testing::TempDir dir;
  fs::path dataset = testing::make_dataset(dir.path() / "ds", 40, /*with_images=*/false);
  fs::path descriptors = dir.path() / "desc";
};

TEST_F(CompareSearch, FlatAgainstExactLosesNothingAndTheCsvSaysSo) {
  const fs::path exact = dir.path() / "exact", flat = dir.path() / "flat", csv = dir.path() / "cmp.csv";
  ASSERT_EQ(testing::run_cli(eval(exact, ""), dir.path()).status, 0);
  ASSERT_EQ(testing::run_cli(eval(flat, "--search faiss:Flat"), dir.path()).status, 0);
  const auto r = testing::run_cli_with_stdout(
      "compare-search " + flat.string() + " " + exact.string() + " --csv " + csv.string(), dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  // The table's row for `search`, split at spaces: search, R@1, R@5, lost@1, lost@5, ...
  const auto cells = [&](const std::string& search) {
    std::istringstream line(r.out.substr(r.out.find("\n  " + search + " ") + 1));
    std::vector<std::string> out(5);
    for (auto& cell : out) line >> cell;
    return out;
  };
  const auto flat_cells = cells("faiss:Flat"), exact_cells = cells("exact");
  EXPECT_EQ(flat_cells, (std::vector<std::string>{"faiss:Flat", "0.7500", exact_cells[2], "0.0000", "0.0000"}))
      << r.out;
  EXPECT_EQ(exact_cells[1], "0.7500") << r.out;
  const std::string table = testing::read_text(csv);
  EXPECT_EQ(table.substr(0, table.find('\n')),
            "dataset,technique,spec,folder,search,recall_at_1,recall_at_5,recall_lost_at_1,recall_lost_at_5,search_s,"
            "train_s,add_s,query_s,speedup,speedup_queries_only");
  EXPECT_NE(table.find(",faiss:Flat,0.75,"), std::string::npos) << table;
  EXPECT_NE(table.find(",exact,0.75,"), std::string::npos) << table;
}

TEST_F(CompareSearch, BadInputIsOneLine) {
  const fs::path exact = dir.path() / "exact", other = dir.path() / "other";
  ASSERT_EQ(testing::run_cli(eval(exact, ""), dir.path()).status, 0);
  fs::create_directories(dir.path() / "desc2");
  fs::copy(descriptors / "ref.npy", dir.path() / "desc2" / "query.npy");
  fs::copy(descriptors / "ref.npy", dir.path() / "desc2" / "ref.npy");
  ASSERT_EQ(testing::run_cli(eval(other, "--search faiss:Flat", (dir.path() / "desc2").string()), dir.path()).status,
            0);
  const auto spec = testing::run_cli("compare-search " + exact.string() + " " + other.string(), dir.path());
  EXPECT_EQ(spec.status, 1);
  EXPECT_NE(spec.err.find("has technique spec"), std::string::npos) << spec.err;
  EXPECT_NE(spec.err.find("only the search may differ"), std::string::npos) << spec.err;
  const auto missing =
      testing::run_cli("compare-search " + exact.string() + " " + (dir.path() / "nope").string(), dir.path());
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("nope/results.json"), std::string::npos) << missing.err;
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
}

}  // namespace
}  // namespace vprbench
