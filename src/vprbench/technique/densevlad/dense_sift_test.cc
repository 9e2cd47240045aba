#include "vprbench/technique/densevlad/dense_sift.h"

#include <cmath>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"

namespace vprbench::densevlad {
namespace {

DenseSiftOptions small_options() {
  DenseSiftOptions o;
  o.image_width = 80;
  o.image_height = 60;
  o.bin_sizes = {4, 6};
  o.step = 3;
  return o;
}

cv::Mat noise_image(int w, int h) {
  cv::Mat img(h, w, CV_8UC3);
  cv::RNG rng(11);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  return img;
}

// vl_dsift frames: x from the offset to W - 1 - 3 * bin size (the extent between the outer bin centres),
// every `step` px; the offset of a scale is floor(1.5 * (largest - size)) as in vl_phow.
int expected_frames(int w, int h, int size, int largest, int step) {
  const int offset = static_cast<int>(std::floor(1.5 * (largest - size)));
  const int nx = (w - 1 - 3 * size - offset) / step + 1;
  const int ny = (h - 1 - 3 * size - offset) / step + 1;
  return nx * ny;
}

TEST(DenseSift, GridSizesOnTexture) {
  const DenseSiftOptions o = small_options();
  const cv::Mat grey = prepare_grey_image(noise_image(80, 60), o);
  ASSERT_EQ(grey.type(), CV_32F);
  ASSERT_EQ(grey.cols, 80);
  ASSERT_EQ(grey.rows, 60);
  std::vector<int> counts;
  for_each_dense_sift_scale(grey, o, [&](const cv::Mat& d) {
    EXPECT_EQ(d.cols, 128);
    counts.push_back(d.rows);
  });
  ASSERT_EQ(counts.size(), 2u);
  EXPECT_EQ(counts[0], expected_frames(80, 60, 4, 6, 3));
  EXPECT_EQ(counts[1], expected_frames(80, 60, 6, 6, 3));
}

TEST(DenseSift, RootSiftRowsAreUnitAndNonNegative) {
  const DenseSiftOptions o = small_options();
  const cv::Mat d = dense_sift_one_scale(prepare_grey_image(noise_image(80, 60), o), 4, 6, o);
  ASSERT_GT(d.rows, 0);
  double min_value = 0;
  cv::minMaxLoc(d, &min_value);
  EXPECT_GE(min_value, 0);
  for (int i = 0; i < d.rows; ++i) EXPECT_NEAR(cv::norm(d.row(i)), 1.0, 1e-4);
}

TEST(DenseSift, FlatImageHasNoDescriptors) {
  const DenseSiftOptions o = small_options();
  const cv::Mat flat(60, 80, CV_8UC3, cv::Scalar(128, 128, 128));
  const cv::Mat d = dense_sift_one_scale(prepare_grey_image(flat, o), 4, 6, o);
  EXPECT_EQ(d.rows, 0);
}

TEST(DenseSift, ResizesAnyInputToTheGrid) {
  const DenseSiftOptions o = small_options();
  const cv::Mat grey = prepare_grey_image(noise_image(33, 17), o);
  EXPECT_EQ(grey.size(), cv::Size(80, 60));
  cv::Mat one_channel(20, 20, CV_8UC1, cv::Scalar(255));
  const cv::Mat g = prepare_grey_image(one_channel, o);
  EXPECT_NEAR(g.at<float>(10, 10), 1.0f, 1e-6);
  EXPECT_THROW(prepare_grey_image(cv::Mat(), o), Error);
}

TEST(DenseSift, BinSizesText) {
  EXPECT_EQ(parse_bin_sizes("4/6/8/10", "t"), (std::vector<int>{4, 6, 8, 10}));
  EXPECT_EQ(format_bin_sizes({4, 6, 8, 10}), "4/6/8/10");
  EXPECT_THROW(parse_bin_sizes("4,6", "t"), Error);
  EXPECT_THROW(parse_bin_sizes("4//6", "t"), Error);
  EXPECT_THROW(parse_bin_sizes("", "t"), Error);
}

TEST(DenseSift, CheckRejectsBadSettings) {
  DenseSiftOptions o;
  EXPECT_NO_THROW(o.check("t"));
  o.step = 0;
  EXPECT_THROW(o.check("t"), Error);
  o = DenseSiftOptions();
  o.bin_sizes = {4, 200};
  EXPECT_THROW(o.check("t"), Error);
  o = DenseSiftOptions();
  o.image_width = 20;
  o.image_height = 20;
  EXPECT_THROW(o.check("t"), Error);  // a 10 px bin (31 px descriptor) does not fit
}

}  // namespace
}  // namespace vprbench::densevlad
