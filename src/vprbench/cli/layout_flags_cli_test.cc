// The ground-truth flags through the real CLI: each layout builds its ground truth with every flag that applies to
// it, and a flag that does not apply is one error line naming the flag and the layout. --soft-tolerance applies to
// every frame-indexed layout, VPR-Bench template folders included.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vprbench/dataset/dataset.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::run_cli;

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

void expect_one_line_error(const CliResult& result, const std::string& must_contain) {
  EXPECT_EQ(result.status, 1) << result.err;
  EXPECT_NE(result.err.find("vprbench: error: "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(must_contain), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
}

// The authors' HOG matrix on corridor under the standard protocol: soft ground truth of +-3 frames gives AUC-PR
// 0.380668 (computed independently of vprbench: the refs r with |r - q| <= 3 that are not positives of q ranked
// below every other ref, then the standard AUC-PR); without it, 0.3353.
TEST(LayoutFlags, SoftToleranceAppliesToATemplateFolder) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  VPRBENCH_REQUIRE_SHARED(hog, "reference_outputs/vprbench_precomputed/corridor/HOG");
  testing::TempDir dir;
  const auto eval = [&](const std::string& name, const std::string& extra) {
    const fs::path out = dir.path() / name;
    const CliResult r = run_cli("eval --dataset " + corridor.string() + " --technique precomputed:" + hog.string() +
                                    " --bootstrap 0 --no-report --out " + out.string() + " " + extra,
                                dir.path());
    EXPECT_EQ(r.status, 0) << r.err;
    return read_json(out / "results.json")["runs"][0];
  };
  const auto plain = eval("plain", "");
  const auto soft = eval("soft", "--soft-tolerance 3");
  EXPECT_NEAR(plain["metrics"]["auc_pr"].get<double>(), 0.3353, 5e-5);
  EXPECT_NEAR(soft["metrics"]["auc_pr"].get<double>(), 0.380668, 5e-7);
  // The run says how its ground truth was built.
  bool noted = false;
  for (const auto& note : soft["notes"])
    noted = noted || note.get<std::string>().find("--soft-tolerance") != std::string::npos;
  EXPECT_TRUE(noted) << soft["notes"].dump(1);
}

// A hand-worked band: 5 queries with positives q -> q; --soft-tolerance 1 makes q - 1 and q + 1 soft (clipped to
// the map), and the positives stay out of the soft band.
TEST(LayoutFlags, SoftToleranceBandOfATemplateByHand) {
  testing::TempDir dir;
  const fs::path dataset = testing::make_dataset(dir.path() / "ds", 5);
  DatasetLoadOptions options;
  options.soft_tolerance_frames = 1;
  const Dataset d = load_dataset(dataset, options);
  EXPECT_EQ(d.layout, "vprbench-template");
  EXPECT_EQ(d.ground_truth.soft_refs, (std::vector<std::vector<int>>{{1}, {0, 2}, {1, 3}, {2, 4}, {3}}));
  ASSERT_EQ(d.ground_truth_notes.size(), 1u);
}

// Each flag that does not apply to the layout is refused before anything is written, naming the flag, the layout
// and the flags it takes.
TEST(LayoutFlags, AFlagThatDoesNotApplyIsRefusedInOneLine) {
  testing::TempDir dir;
  const fs::path dataset = testing::make_dataset(dir.path() / "ds", 4);
  const fs::path scores = testing::write_scores(dir.path() / "s.npy", 4, 4);
  for (const std::string flag : {"--positive-radius 10", "--soft-radius 30", "--frame-tolerance 2",
                                 "--heading-threshold 30", "--msls-subset night"}) {
    SCOPED_TRACE(flag);
    const fs::path out = dir.path() / "out";
    const CliResult r = run_cli("eval --dataset " + dataset.string() + " --technique precomputed:" + scores.string() +
                                    " --no-report --out " + out.string() + " " + flag,
                                dir.path());
    expect_one_line_error(r, flag.substr(0, flag.find(' ')) +
                                 " does not apply to the vprbench-template layout (it "
                                 "takes --soft-tolerance)");
    EXPECT_FALSE(fs::exists(out)) << "nothing is written";
  }
  // gmberton: a geo-tagged layout takes radii, not frames, nor the GPS CSV's headings.
  const fs::path db = dir.path() / "g" / "database", q = dir.path() / "g" / "queries";
  for (const char* e : {"400000", "400010"})
    testing::write_text(db / (std::string("@") + e + ".00@5000000.00@.jpg"), "");
  testing::write_text(q / "@400001.00@5000000.00@.jpg", "");
  const fs::path g_scores = testing::write_scores(dir.path() / "g.npy", 1, 2);
  for (const std::string flag : {"--soft-tolerance 2", "--heading-threshold 30"}) {
    SCOPED_TRACE(flag);
    const CliResult r =
        run_cli("eval --dataset " + (dir.path() / "g").string() + " --technique precomputed:" + g_scores.string() +
                    " --no-report --out " + (dir.path() / "gout").string() + " " + flag,
                dir.path());
    expect_one_line_error(r, flag.substr(0, flag.find(' ')) +
                                 " does not apply to the gmberton layout (it takes --positive-radius, --soft-radius)");
  }
}

}  // namespace
}  // namespace vprbench
