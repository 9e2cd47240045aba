#include "vprbench/dataset/synthetic_dataset.h"

#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

SyntheticDatasetOptions small() {
  SyntheticDatasetOptions o;
  o.frames = 6;
  o.width = 64;
  o.height = 48;
  o.stride = 30;
  o.lateral_shift_x = 8;
  o.lateral_shift_y = 4;
  return o;
}

TEST(SyntheticDataset, SameSeedSameBytesOtherSeedOtherBytes) {
  testing::TempDir dir;
  write_synthetic_dataset(dir.path() / "a", small());
  write_synthetic_dataset(dir.path() / "b", small());
  auto other = small();
  other.seed = 2;
  write_synthetic_dataset(dir.path() / "c", other);
  for (const char* part : {"query", "ref"}) {
    for (int i = 0; i < 6; ++i) {
      const auto name = fs::path(part) / (std::to_string(i) + ".png");
      EXPECT_EQ(slurp(dir.path() / "a" / name), slurp(dir.path() / "b" / name)) << name;
      EXPECT_NE(slurp(dir.path() / "a" / name), slurp(dir.path() / "c" / name)) << name;
    }
  }
  EXPECT_EQ(slurp(dir.path() / "a" / "ground_truth.csv"), slurp(dir.path() / "b" / "ground_truth.csv"));
}

TEST(SyntheticDataset, SizesAndTemplateLayout) {
  testing::TempDir dir;
  SyntheticDatasetOptions o;  // the demo's defaults
  write_synthetic_dataset(dir.path(), o);
  const Dataset d = load_dataset(dir.path());
  ASSERT_EQ(d.query_images.size(), 40u);
  ASSERT_EQ(d.ref_images.size(), 40u);
  for (const auto& file : {d.query_images.front(), d.ref_images.back()}) {
    const cv::Mat img = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(img.cols, 256);
    EXPECT_EQ(img.rows, 192);
    EXPECT_EQ(img.channels(), 3);
  }
  ASSERT_EQ(d.ground_truth.num_queries(), 40u);
  EXPECT_EQ(d.ground_truth.refs[0], (std::vector<int>{0, 1}));
  EXPECT_EQ(d.ground_truth.refs[17], (std::vector<int>{16, 17, 18}));
  EXPECT_EQ(d.ground_truth.refs[39], (std::vector<int>{38, 39}));
}

TEST(SyntheticDataset, GroundTruthCsvText) {
  auto o = small();
  o.frames = 4;
  EXPECT_EQ(synthetic_ground_truth_csv(o), "query,refs\n0,0 1\n1,0 1 2\n2,1 2 3\n3,2 3\n");
  o.tolerance = 0;
  EXPECT_EQ(synthetic_ground_truth_csv(o), "query,refs\n0,0\n1,1\n2,2\n3,3\n");
}

// The query traversal shows the same places, changed: a query frame is closer (in pixels, after
// removing the global brightness difference) to its own ref than to a ref two places away, and its
// mean brightness differs from the ref's.
TEST(SyntheticDataset, QueriesAreChangedViewsOfTheirPlaces) {
  const SyntheticTraversals t = render_synthetic_traversals(SyntheticDatasetOptions{});
  ASSERT_EQ(t.query.size(), 40u);
  int nearest_own = 0;
  for (int i = 0; i + 2 < 40; ++i) {
    cv::Mat q, r0, r2;
    cv::Mat qf, r0f, r2f;
    t.query[i].convertTo(qf, CV_32F);
    t.ref[i].convertTo(r0f, CV_32F);
    t.ref[i + 2].convertTo(r2f, CV_32F);
    auto centred = [](const cv::Mat& m) { return cv::Mat(m - cv::mean(m)); };
    const cv::Mat qc = centred(qf);
    nearest_own += cv::norm(qc, centred(r0f)) < cv::norm(qc, centred(r2f));
    EXPECT_GT(std::abs(cv::mean(qf)[0] - cv::mean(r0f)[0]), 5.0) << i;
  }
  EXPECT_GE(nearest_own, 34);  // of 38
}

TEST(SyntheticDataset, RefusesBadOptionsAndStaleFolders) {
  testing::TempDir dir;
  auto o = small();
  o.lateral_shift_x = o.stride;  // a query would sit nearer the next place
  EXPECT_THROW(write_synthetic_dataset(dir.path() / "x", o), Error);
  o = small();
  o.frames = 1;
  EXPECT_THROW(write_synthetic_dataset(dir.path() / "x", o), Error);
  write_synthetic_dataset(dir.path() / "y", small());
  try {
    write_synthetic_dataset(dir.path() / "y", small());
    FAIL() << "wrote over an existing dataset";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("already exists"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vprbench
