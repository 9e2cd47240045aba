#include "vprbench/technique/cohog/regional_hog.h"

#include <cmath>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"

namespace vprbench::cohog {
namespace {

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
