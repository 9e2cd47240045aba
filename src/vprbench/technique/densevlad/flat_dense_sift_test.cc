#include "vprbench/technique/densevlad/flat_dense_sift.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vprbench/io/image_io.h"
#include "vprbench/technique/densevlad/dense_sift.h"
#include "vprbench/testing/densevlad_vlfeat.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::densevlad {
namespace {

// Every frame of FlatDenseSift against vl_dsift: the same count, the grid in the same order (frame i's
// centre is offset + step * (i mod nx, i div nx) + 1.5 bins), norms to 1e-6 and, for every frame above
// `min_norm`, all 128 values to 1e-4. Below it both divide rounding noise by a tiny norm: vl_dsift's
// column integrals (running sums over 480 rows in float) lose about 1e-5 absolute, so a frame whose
// gradients are of that order has no reproducible direction (those frames are dropped by DenseVLAD's
// contrast threshold, 0.005, anyway).
void expect_same_as_vl_dsift(const cv::Mat& smoothed, int bin_size, int step, int offset, float min_norm) {
  SCOPED_TRACE("bin " + std::to_string(bin_size) + " step " + std::to_string(step) + " offset " +
               std::to_string(offset) + " image " + std::to_string(smoothed.cols) + "x" +
               std::to_string(smoothed.rows));
  // The oracle: vlfeat's own vl_dsift (flat window), an independent implementation of the same algorithm.
  const testing::VlDsiftFlat oracle(smoothed, bin_size, step, offset, 1.5);
  FlatDenseSift sift;
  sift.compute(smoothed.ptr<float>(), smoothed.cols, smoothed.rows, bin_size, step, offset, 1.5);
  ASSERT_EQ(sift.frames(), oracle.frames());
  std::vector<float> d(static_cast<std::size_t>(sift.frames()) * 128), norms(sift.frames());
  for (int r = 0; r < sift.frames_y(); ++r)
    sift.row(r, d.data() + static_cast<std::size_t>(r) * sift.frames_x() * 128,
             norms.data() + static_cast<std::size_t>(r) * sift.frames_x());
  double worst = 0, worst_norm = 0;
  int compared = 0;
  for (int i = 0; i < sift.frames(); ++i) {
    const double cx = offset + step * (i % sift.frames_x()) + 1.5 * bin_size;
    const double cy = offset + step * (i / sift.frames_x()) + 1.5 * bin_size;
    ASSERT_EQ(oracle.keypoint(i).x, cx) << "frame " << i;
    ASSERT_EQ(oracle.keypoint(i).y, cy) << "frame " << i;
    const float oracle_norm = static_cast<float>(oracle.keypoint(i).norm);
    worst_norm = std::max(worst_norm, static_cast<double>(std::fabs(norms[i] - oracle_norm)));
    if (oracle_norm < min_norm) continue;
    ++compared;
    for (int j = 0; j < 128; ++j)
      worst = std::max(worst, static_cast<double>(std::fabs(d[i * 128 + j] - oracle.descriptors()[i * 128 + j])));
  }
  EXPECT_LT(worst_norm, 1e-6);
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(compared, sift.frames() / 4);  // corridor is dark: about 40% of its frames pass 0.005
}

cv::Mat smoothed_for(const cv::Mat& grey, int bin_size) {
  DenseSiftOptions o;
  return smooth_for_scale(grey, bin_size, o);
}

// A synthetic image with texture at every orientation: random noise plus rings and a ramp, odd sizes.
cv::Mat synthetic_grey(int w, int h) {
  cv::Mat img(h, w, CV_32F);
  cv::RNG rng(3);
  rng.fill(img, cv::RNG::UNIFORM, 0.0, 0.3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.at<float>(y, x) +=
          0.4f * static_cast<float>(0.5 + 0.5 * std::sin(0.3 * std::hypot(x - w / 3.0, y - h / 2.0))) + 0.3f * x / w;
  return img;
}

TEST(FlatDenseSift, SameAsVlDsiftOnSyntheticImages) {
  for (const auto& size : {cv::Size(131, 97), cv::Size(64, 51)}) {
    const cv::Mat grey = synthetic_grey(size.width, size.height);
    for (const int bin : {3, 4, 5, 6, 8, 10})
      for (const int step : {1, 2, 3})
        for (const int offset : {0, 1, 6}) {
          if (offset + 3 * bin + 1 > std::min(size.width, size.height)) continue;
          expect_same_as_vl_dsift(smoothed_for(grey, bin), bin, step, offset, 0.0f);
        }
  }
}

TEST(FlatDenseSift, SameAsVlDsiftOnCorridor) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  DenseSiftOptions o;
  for (const char* name : {"query/0.jpg", "ref/57.jpg"}) {
    const cv::Mat grey = prepare_grey_image(read_image_bgr(corridor / name), o);
    for (const int bin : {4, 6, 8, 10})
      expect_same_as_vl_dsift(smoothed_for(grey, bin), bin, bin == 6 ? 3 : 2,
                              static_cast<int>(std::floor(1.5 * (10 - bin))), 0.005f);
  }
}

TEST(FlatDenseSift, FlatImageHasZeroNorms) {
  const cv::Mat flat(40, 40, CV_32F, cv::Scalar(0.5));
  FlatDenseSift sift;
  sift.compute(flat.ptr<float>(), 40, 40, 4, 2, 0, 1.5);
  ASSERT_GT(sift.frames(), 0);
  std::vector<float> d(static_cast<std::size_t>(sift.frames_x()) * 128), norms(sift.frames_x());
  sift.row(0, d.data(), norms.data());
  for (const float n : norms) EXPECT_EQ(n, 0.0f);
}

TEST(FlatDenseSift, NoFramesWhenTheDescriptorDoesNotFit) {
  const cv::Mat small(20, 20, CV_32F, cv::Scalar(0.5));
  FlatDenseSift sift;
  sift.compute(small.ptr<float>(), 20, 20, 8, 2, 0, 1.5);  // a descriptor spans 3 x 8 + 1 = 25 px
  EXPECT_EQ(sift.frames(), 0);
}

// The whole per-scale path (drop below the contrast threshold, RootSIFT) against the same path on vl_dsift:
// the same frames kept, but for the odd frame whose norm lies within rounding (1e-7) of the threshold
// (one of 33 225 on query/10 at bin 6), and the squared RootSIFT values (the L1-normalised SIFT) to 1e-5. The RootSIFT
// values themselves differ by up to 1e-3, where a SIFT value is near 0: sqrt(1e-6) = 1e-3, so the square
// root turns vl_dsift's own 1e-6 rounding into 1e-3. The VLAD built from them agrees to 1e-5 (densevlad_test).
TEST(FlatDenseSift, DenseSiftOneScaleMatchesTheVlfeatPath) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  DenseSiftOptions o;
  const cv::Mat grey = prepare_grey_image(read_image_bgr(corridor / "query/10.jpg"), o);
  const cv::Mat synthetic = synthetic_grey(o.image_width, o.image_height);
  for (const cv::Mat* image : {&grey, &synthetic})
    for (const int bin : o.bin_sizes) {
      const cv::Mat fast = dense_sift_one_scale(*image, bin, 10, o);
      const cv::Mat reference = testing::dense_sift_one_scale_vlfeat(*image, bin, 10, o);
      ASSERT_LE(std::abs(fast.rows - reference.rows), 2) << "bin " << bin;
      ASSERT_GT(fast.rows, 1000);
      // Pair the rows in order; a row of one side without a partner (a threshold flip) is skipped.
      const cv::Mat a = fast.mul(fast), b = reference.mul(reference);
      const auto row_difference = [&](int i, int j) {
        double worst = 0;
        cv::minMaxLoc(cv::abs(a.row(i) - b.row(j)), nullptr, &worst);
        return worst;
      };
      int i = 0, j = 0, skipped = 0;
      double worst = 0;
      while (i < a.rows && j < b.rows) {
        const double d = row_difference(i, j);
        if (d < 1e-5) {
          worst = std::max(worst, d);
          ++i;
          ++j;
        } else if (i + 1 < a.rows && row_difference(i + 1, j) < 1e-5) {
          ++i;
          ++skipped;
        } else {
          ++j;
          ++skipped;
        }
      }
      EXPECT_LE(skipped + (a.rows - i) + (b.rows - j), 2) << "bin " << bin;
      EXPECT_LT(worst, 1e-5) << "bin " << bin;
    }
}

}  // namespace
}  // namespace vprbench::densevlad
