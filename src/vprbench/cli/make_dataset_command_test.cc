// `vprbench make-dataset variations` through the real binary: a set is written where asked, and bad input
// (no --from, a source that is not a dataset, an --out already holding files) is one clear line and a
// nonzero exit.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "vprbench/dataset/synthetic_dataset.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;

std::size_t lines_of(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

class MakeDatasetCommand : public ::testing::Test {
 protected:
  MakeDatasetCommand() {
    SyntheticDatasetOptions options;
    options.frames = 6;
    options.width = 64;
    options.height = 48;
    write_synthetic_dataset(source, options);
  }
  testing::TempDir dir;
  fs::path source = dir.path() / "route";
};

TEST_F(MakeDatasetCommand, WritesAVariationSet) {
  const fs::path out = dir.path() / "set";
  const auto result = testing::run_cli("make-dataset variations --from " + source.string() + " --out " + out.string() +
                                           " --axes yaw,noise --range yaw=0:10:5 --seed 3",
                                       dir.path());
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(fs::is_regular_file(out / "layout.json"));
  EXPECT_TRUE(fs::is_regular_file(out / "A" / "yaw_02.png"));
  EXPECT_FALSE(fs::exists(out / "A" / "yaw_03.png"));
  EXPECT_TRUE(fs::is_regular_file(out / "B" / "noise_07.png"));
}

TEST_F(MakeDatasetCommand, MissingFromIsAUsageError) {
  const auto result = testing::run_cli("make-dataset variations --out " + (dir.path() / "set").string(), dir.path());
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.err.find("--from"), std::string::npos) << result.err;
}

TEST_F(MakeDatasetCommand, ASourceThatIsNotADatasetIsOneLine) {
  fs::create_directories(dir.path() / "empty");
  testing::write_text(dir.path() / "empty" / "notes.txt", "not a dataset\n");
  const auto result = testing::run_cli(
      "make-dataset variations --from " + (dir.path() / "empty").string() + " --out " + (dir.path() / "set").string(),
      dir.path());
  EXPECT_EQ(result.status, 1);
  EXPECT_EQ(lines_of(result.err), 1u) << result.err;
  EXPECT_EQ(result.err.rfind("vprbench: error: ", 0), 0u) << result.err;
  EXPECT_NE(result.err.find("empty"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir.path() / "set"));
}

TEST_F(MakeDatasetCommand, AnExistingOutIsOneLine) {
  const fs::path out = dir.path() / "taken";
  testing::write_text(out / "keep.txt", "mine\n");
  const auto result =
      testing::run_cli("make-dataset variations --from " + source.string() + " --out " + out.string(), dir.path());
  EXPECT_EQ(result.status, 1);
  EXPECT_EQ(lines_of(result.err), 1u) << result.err;
  EXPECT_NE(result.err.find("not empty"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("--force"), std::string::npos) << result.err;
  EXPECT_TRUE(fs::exists(out / "keep.txt"));
}

TEST_F(MakeDatasetCommand, BadOptionValuesAreOneLine) {
  for (const std::string bad : {"--naming dtu", "--size 12", "--range yaw=0:10", "--axes roll", "--border white",
                                "--place-a 2 --place-b 2", "--full-grid"}) {
    const auto result = testing::run_cli(
        "make-dataset variations --from " + source.string() + " --out " + (dir.path() / "bad").string() + " " + bad,
        dir.path());
    EXPECT_EQ(result.status, 1) << bad << ": " << result.err;
    EXPECT_EQ(lines_of(result.err), 1u) << bad << ": " << result.err;
    EXPECT_FALSE(fs::exists(dir.path() / "bad")) << bad;
  }
}

}  // namespace
}  // namespace vprbench
