#include "vprbench/technique/cohog/regional_hog.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <tuple>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/io/image_io.h"
#include "vprbench/technique/cohog/cell_matcher.h"
#include "vprbench/technique/cohog/gradient_rows.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::cohog {
namespace {

// The regional HOG's histograms as they were summed before the column order (one running sum per bin, pixel
// after pixel), around the same gradients and blocks: the new order must give the same bits.
float rh_test_float_mod(float a, int unit) {
  const int q = static_cast<int>(static_cast<double>(a) / unit);
  double r = static_cast<double>(a) - static_cast<double>(q) * unit;
  if (r < 0) r += unit;
  if (r >= unit) r -= unit;
  return static_cast<float>(r);
}

cv::Mat rh_test_one_chain_regional_hog(const cv::Mat& gray_u8, int cell, int bins, cv::Mat* factors) {
  check_regional_hog_input(gray_u8, cell);
  const int cells_y = gray_u8.rows / cell, cells_x = gray_u8.cols / cell;
  cv::Mat weighted, angle;
  if (!regional_hog_gradients(gray_u8, weighted, angle)) {
    if (factors) factors->release();
    return cv::Mat((cells_y - 1) * (cells_x - 1), 4 * bins, CV_32F,
                   cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  }
  // The original's integer `angle_unit = 360 / bin_size` and its typed C: `cdef float` magnitude,
  // angle and remainder; `(1.0 - mod / unit)` is double, `(mod / unit)` float.
  const int unit = 360 / bins;
  const auto unit_f = static_cast<float>(unit);
  std::vector<double> cells(static_cast<std::size_t>(cells_y * cells_x * bins), 0.0);
  for (int i = 0; i < cells_y; ++i)
    for (int j = 0; j < cells_x; ++j) {
      double* hist = &cells[static_cast<std::size_t>((i * cells_x + j) * bins)];
      for (int y = i * cell; y < (i + 1) * cell; ++y) {
        const double* wr = weighted.ptr<double>(y);
        const double* ar = angle.ptr<double>(y);
        for (int x = j * cell; x < (j + 1) * cell; ++x) {
          const auto strength = static_cast<float>(std::fabs(wr[x]));
          const auto a = static_cast<float>(ar[x]);
          const int idx = static_cast<int>(a / unit_f);
          const float mod = rh_test_float_mod(a, unit);
          int lo = idx, hi = (idx + 1) % bins;
          if (idx == bins) {
            lo = idx - 1;
            hi = idx % bins;
          }
          hist[lo] += static_cast<double>(strength) * (1.0 - static_cast<double>(mod / unit_f));
          hist[hi] += static_cast<double>(strength * (mod / unit_f));
        }
      }
    }
  return regional_hog_blocks(cells, cells_y, cells_x, bins, factors);
}

// Checks every block has its mass only at bin `bin` of each of its 4 cells and unit L2 norm. (cv::phase is
// a fast approximation: a 90-degree gradient may come out a hair off, leaving ~1e-17 in the next bin.)
void expect_single_bin(const cv::Mat& blocks, int bins, int bin) {
  for (int b = 0; b < blocks.rows; ++b) {
    double sq = 0;
    for (int k = 0; k < blocks.cols; ++k) {
      const float v = blocks.at<float>(b, k);
      sq += static_cast<double>(v) * v;
      if (k % bins != bin) {
        ASSERT_LT(std::fabs(v), 1e-6f) << "block " << b << " value " << k;
      }
    }
    ASSERT_NEAR(sq, 1.0, 1e-6) << "block " << b;
  }
}

// gradient_rows against the OpenCV calls it replaces (regional_hog_gradients: cv::Sobel, cv::addWeighted,
// cv::phase), value for value, on sizes that leave every tail of its 8-lane loops, and on a real image.
TEST(RegionalHog, GradientRowsAreOpenCVsBitForBit) {
  if (!gradient_rows_available()) GTEST_SKIP() << "no AVX-512F: regional_hog uses the OpenCV calls themselves";
  std::vector<cv::Mat> images;
  for (const cv::Size size : {cv::Size(512, 512), cv::Size(37, 53), cv::Size(100, 100), cv::Size(3, 3), cv::Size(17, 9),
                              cv::Size(513, 260)}) {
    cv::Mat noise(size, CV_8U);
    cv::randu(noise, 0, 256);
    images.push_back(noise);
    cv::Mat ramp(size, CV_8U);
    for (int r = 0; r < ramp.rows; ++r)
      for (int c = 0; c < ramp.cols; ++c) ramp.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>((3 * c + r) % 256);
    images.push_back(ramp);
  }
  // Every third image of the two real datasets at hand, as CoHOG sees them (grey, 512 x 512): all 622 take
  // about ten seconds, most of it OpenCV's.
  std::size_t real = 0, seen = 0;
  if (const auto shared = testing::shared_dir())
    for (const char* name : {"corridor", "gardenspoint_day_cohog_thumbs"})
      for (const char* side : {"query", "ref"}) {
        const auto folder = *shared / "datasets" / name / side;
        if (!std::filesystem::is_directory(folder)) continue;
        for (const auto& entry : std::filesystem::directory_iterator(folder)) {
          if (entry.path().extension() != ".jpg" && entry.path().extension() != ".png") continue;
          if (seen++ % 3 != 0) continue;
          cv::Mat gray, resized;
          cv::cvtColor(read_image_bgr(entry.path()), gray, cv::COLOR_BGR2GRAY);
          cv::resize(gray, resized, cv::Size(512, 512), 0, 0, cv::INTER_LINEAR);
          images.push_back(resized);
          ++real;
        }
      }
  std::printf("[ gradient rows ] %zu synthetic and %zu real images\n", images.size() - real, real);
  for (const cv::Mat& gray : images) {
    cv::Mat weighted, angle;
    ASSERT_TRUE(regional_hog_gradients(gray, weighted, angle));
    // The table of the float64 image the OpenCV calls started from.
    double max_value = 0;
    cv::minMaxLoc(gray, nullptr, &max_value);
    double table[256];
    for (int v = 0; v < 256; ++v) table[v] = std::sqrt(static_cast<double>(v) / max_value) * 255;
    int rows_seen = 0;
    const auto bytes = sizeof(double) * static_cast<std::size_t>(gray.cols);
    gradient_rows(gray, table, gray.rows, [&](int y, const double* w, const double* a) {
      EXPECT_EQ(y, rows_seen++);
      EXPECT_EQ(std::memcmp(w, weighted.ptr<double>(y), bytes), 0) << gray.size() << " row " << y << " (weighted)";
      EXPECT_EQ(std::memcmp(a, angle.ptr<double>(y), bytes), 0) << gray.size() << " row " << y << " (angle)";
    });
    EXPECT_EQ(rows_seen, gray.rows);
  }
}

TEST(RegionalHog, SameBitsAsOneRunningSumPerBin) {
  // Random texture, and a smooth scene (ramps and a disc: long runs of pixels voting the same bins).
  cv::Mat noise(512, 512, CV_8U), smooth(256, 320, CV_8U);
  cv::randu(noise, 0, 256);
  for (int r = 0; r < smooth.rows; ++r)
    for (int c = 0; c < smooth.cols; ++c)
      smooth.at<std::uint8_t>(r, c) =
          static_cast<std::uint8_t>((r - 128) * (r - 128) + (c - 160) * (c - 160) < 4000 ? 200 - r / 3 : c / 2 + r / 4);
  for (const auto& [img, cell, bins] : {std::tuple{noise, 16, 8}, {smooth, 16, 8}, {smooth, 8, 9}, {noise, 32, 1}}) {
    cv::Mat factors, expected_factors;
    const cv::Mat got = regional_hog(img, cell, bins, &factors);
    const cv::Mat expected = rh_test_one_chain_regional_hog(img, cell, bins, &expected_factors);
    ASSERT_EQ(got.size(), expected.size());
    ASSERT_EQ(factors.size(), expected_factors.size());
    EXPECT_EQ(std::memcmp(got.data, expected.data, got.total() * got.elemSize()), 0)
        << "cell " << cell << " bins " << bins;
    EXPECT_EQ(std::memcmp(factors.data, expected_factors.data, factors.total() * factors.elemSize()), 0)
        << "cell " << cell << " bins " << bins;
  }
}

TEST(RegionalHog, ShapeIsBlocksByFourCellsOfBins) {
  cv::Mat img(512, 512, CV_8U);
  cv::randu(img, 0, 256);
  const cv::Mat h = regional_hog(img, 16, 8);
  EXPECT_EQ(h.rows, 961);
  EXPECT_EQ(h.cols, 32);
  EXPECT_EQ(h.type(), CV_32F);
}

TEST(RegionalHog, HorizontalRampVotesOnlyBinZero) {
  // Brightness rising left to right: gx >= 0, gy = 0, angle 0 everywhere: all votes in bin 0 (r = 0).
  cv::Mat img(64, 64, CV_8U);
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) img.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(3 * c + 10);
  expect_single_bin(regional_hog(img, 16, 8), 8, 0);
}

TEST(RegionalHog, VerticalRampVotesOnlyTheNinetyDegreeBin) {
  // Brightness rising top to bottom: angle 90 degrees = bin 2 of 8 exactly (r = 0).
  cv::Mat img(64, 64, CV_8U);
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) img.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(3 * r + 10);
  expect_single_bin(regional_hog(img, 16, 8), 8, 2);
  // With 4 bins of 90 degrees the same image votes bin 1.
  expect_single_bin(regional_hog(img, 16, 4), 4, 1);
}

TEST(RegionalHog, FlatImageGivesZeroBlocksAndBlankGivesNaN) {
  const cv::Mat flat(64, 64, CV_8U, cv::Scalar(90));
  EXPECT_EQ(cv::countNonZero(regional_hog(flat, 16, 8)), 0);  // zero blocks stay zero (no 0/0)
  const cv::Mat blank(64, 64, CV_8U, cv::Scalar(0));
  const cv::Mat h = regional_hog(blank, 16, 8);
  EXPECT_TRUE(std::isnan(h.at<float>(0, 0)));  // the original divides by max = 0
}

TEST(RegionalHog, RejectsWrongInput) {
  EXPECT_THROW(regional_hog(cv::Mat(64, 64, CV_8UC3, cv::Scalar(1, 2, 3)), 16, 8), Error);
  EXPECT_THROW(regional_hog(cv::Mat(20, 20, CV_8U, cv::Scalar(1)), 16, 8), Error);
}

}  // namespace
}  // namespace vprbench::cohog
