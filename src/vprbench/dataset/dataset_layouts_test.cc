// The dataset layout table: which layout a folder is loaded through, and the one error for a folder that
// fits none.
#include "vprbench/dataset/dataset_layouts.h"

#include <gtest/gtest.h>

#include <fstream>

#include "vprbench/core/error.h"
#include "vprbench/dataset/synthetic_dataset.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using vprbench::testing::TempDir;

void write_ground_truth_csv(const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / "ground_truth.csv") << "query,refs\n0,0\n1,1 2\n";
}

TEST(DatasetLayouts, TableListsEachLayoutOnceInTheOrderTried) {
  std::vector<std::string> names;
  for (const auto& layout : dataset_layouts()) {
    names.push_back(layout.name);
    EXPECT_TRUE(!layout.description.empty() && !layout.looks_for.empty()) << layout.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"msls", "vprbench-template", "dbstruct-mat", "ground-truth-only",
                                             "gmberton", "frame-aligned", "gps-csv"}));
}

TEST(DatasetLayouts, GroundTruthOnlyFolderPicksTheGroundTruthOnlyLayout) {
  TempDir dir;
  write_ground_truth_csv(dir.path());
  EXPECT_EQ(detect_dataset_layout(dir.path()).name, "ground-truth-only");
  DatasetLoadOptions options;
  options.num_refs_hint = 2;  // ref 2 of query 1 is then out of range
  const Dataset dataset = load_dataset(dir.path(), options);
  EXPECT_FALSE(dataset.has_images());
  EXPECT_EQ(dataset.num_queries, 2u);
  EXPECT_EQ(dataset.num_refs, 2u);
  EXPECT_EQ(dataset.ground_truth_report.dropped_out_of_range, 1u);
}

TEST(DatasetLayouts, TemplateFolderPicksTheTemplateLayout) {
  TempDir dir;
  const fs::path root = dir.path() / "route";
  // Three tiny places: enough for a template folder, quick to write.
  write_synthetic_dataset(
      root, {.frames = 3, .width = 32, .height = 24, .stride = 16, .lateral_shift_x = 2, .lateral_shift_y = 2});
  EXPECT_EQ(detect_dataset_layout(root).name, "vprbench-template");
  const Dataset dataset = load_dataset(root);
  EXPECT_EQ(dataset.name, "route");
  EXPECT_EQ(dataset.query_images.size(), 3u);
  EXPECT_EQ(dataset.num_refs, 3u);
  EXPECT_EQ(dataset.num_queries, 3u);

  // Half a template is still the template's, which names what is missing.
  fs::remove_all(root / "ref");
  EXPECT_EQ(detect_dataset_layout(root).name, "vprbench-template");
  try {
    load_dataset(root);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), root.string() + ": has a query/ folder but no ref/ folder");
  }
}

TEST(DatasetLayouts, SharedCorridorIsTheTemplate) {
  VPRBENCH_REQUIRE_SHARED(dir, "datasets/corridor");
  EXPECT_EQ(detect_dataset_layout(dir).name, "vprbench-template");
}

TEST(DatasetLayouts, FolderThatFitsNoLayoutNamesEveryLayout) {
  TempDir dir;
  std::ofstream(dir.path() / "notes.txt") << "not a dataset\n";
  try {
    load_dataset(dir.path());
    FAIL();
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(dir.path().string() + ": no known dataset layout fits this folder (", 0), 0u) << msg;
    for (const auto& layout : dataset_layouts())
      EXPECT_NE(msg.find(layout.name + ": " + layout.looks_for), std::string::npos) << msg;
    EXPECT_NE(msg.find("ground_truth_new.npy or ground_truth.csv"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace vprbench
