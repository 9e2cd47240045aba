#include "vprbench/technique/cohog/entropy_map.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::cohog {
namespace {

TEST(RankEntropy, ConstantImageHasZeroEntropy) {
  const cv::Mat flat(20, 30, CV_8U, cv::Scalar(77));
  const cv::Mat e = RankEntropy(5).apply(flat);
  EXPECT_EQ(cv::countNonZero(e), 0);
}

TEST(RankEntropy, HandWorkedTwoLevelNeighbourhood) {
  // Radius 1 disk = the centre and its 4 neighbours. At the centre of a 3x3 image with a 0/255 cross
  // pattern the 5 pixels are {0, 255, 255, 255, 255}: H = -(1/5 log2 1/5 + 4/5 log2 4/5).
  cv::Mat img(3, 3, CV_8U, cv::Scalar(255));
  img.at<std::uint8_t>(1, 1) = 0;
  const cv::Mat e = RankEntropy(1).apply(img);
  const double expected = -(0.2 * std::log2(0.2) + 0.8 * std::log2(0.8));
  EXPECT_NEAR(e.at<double>(1, 1), expected, 1e-15);
  // Corner (0,0): in-image pixels {(0,0), (1,0), (0,1)} all 255: entropy 0 (outside pixels not counted).
  EXPECT_EQ(e.at<double>(0, 0), 0.0);
  // Edge (0,1): {(0,1), (0,0), (0,2), (1,1)} = {255, 255, 255, 0}: H of (1/4, 3/4).
  EXPECT_NEAR(e.at<double>(0, 1), -(0.25 * std::log2(0.25) + 0.75 * std::log2(0.75)), 1e-15);
}

TEST(RankEntropy, EightRowsAtOnceGiveTheSameBitsAsOneRowAtATime) {
  // Sizes around the eight-row groups (a last group of 1..7 rows), noise and a few-level image, radii 0..7.
  for (const auto& [rows, cols, levels, radius] : {std::tuple{100, 100, 256, 5},
                                                   {37, 23, 256, 5},
                                                   {9, 64, 4, 3},
                                                   {8, 8, 256, 7},
                                                   {5, 40, 256, 0},
                                                   {66, 3, 16, 2}}) {
    cv::Mat img(rows, cols, CV_8U);
    cv::randu(img, 0, levels);
    const RankEntropy entropy(radius);
    const cv::Mat fast = entropy.apply(img), reference = entropy.apply_one_row_at_a_time(img);
    ASSERT_EQ(fast.size(), reference.size());
    EXPECT_EQ(std::memcmp(fast.data, reference.data, fast.total() * fast.elemSize()), 0)
        << rows << " x " << cols << ", radius " << radius;
  }
}

TEST(RankEntropy, RejectsBadInput) {
  EXPECT_THROW(RankEntropy(-1), Error);
  EXPECT_THROW(RankEntropy(5).apply(cv::Mat(4, 4, CV_32F, cv::Scalar(0))), Error);
}

// scikit-image 0.19 on /usr/bin/python3 is the oracle: bit-identical output expected.
TEST(RankEntropy, MatchesSkimageBitForBit) {
  if (!std::filesystem::exists("/usr/bin/python3") ||
      std::system("/usr/bin/python3 -c 'import skimage.filters.rank, numpy' 2>/dev/null") != 0)
    GTEST_SKIP() << "/usr/bin/python3 with scikit-image not found; skipping the skimage oracle";
  testing::TempDir dir;
  cv::Mat img(100, 100, CV_8U);
  cv::RNG rng(12345);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  // A few flat and low-variety patches, like real images.
  img(cv::Rect(10, 10, 30, 20)).setTo(40);
  cv::Mat patch = img(cv::Rect(60, 50, 25, 40));
  for (int r = 0; r < patch.rows; ++r)
    for (int c = 0; c < patch.cols; ++c) patch.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>((r + c) % 3 * 7);
  cv::Mat as_float;
  img.convertTo(as_float, CV_64F);
  write_npy(dir.path() / "in.npy", as_float.ptr<double>(), {100, 100});
  const std::string script = dir.path().string() + "/oracle.py";
  std::ofstream(script) << "import sys, numpy as np\n"
                           "from skimage.filters.rank import entropy\n"
                           "from skimage.morphology import disk\n"
                           "img = np.load(sys.argv[1]).astype(np.uint8)\n"
                           "np.save(sys.argv[2], entropy(img, disk(5)))\n";
  const std::string cmd =
      "/usr/bin/python3 " + script + " " + (dir.path() / "in.npy").string() + " " + (dir.path() / "out.npy").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::vector<double> expected = read_npy(dir.path() / "out.npy").to_doubles();
  const cv::Mat ours = RankEntropy(5).apply(img);
  ASSERT_EQ(expected.size(), ours.total());
  std::size_t differ = 0;
  for (int i = 0; i < 100 * 100; ++i)
    differ += expected[static_cast<std::size_t>(i)] != ours.at<double>(i / 100, i % 100);
  EXPECT_EQ(differ, 0u);
}

TEST(RegionGoodness, ThresholdIsInclusiveAndWindowIsTwoCells) {
  // Entropy 3.2 bits everywhere: 3.2 / 8 = 0.4 = ET, kept (>=); 3.19 is dropped.
  cv::Mat at(64, 64, CV_64F, cv::Scalar(3.2));
  cv::Mat g = region_goodness(at, 16, 3, 0.4);
  EXPECT_EQ(cv::countNonZero(g), 9);
  cv::Mat below(64, 64, CV_64F, cv::Scalar(3.19));
  EXPECT_EQ(cv::countNonZero(region_goodness(below, 16, 3, 0.4)), 0);
  // Raise only the window of block (1, 2): rows 16..47, cols 32..63. Blocks overlapping half of it
  // reach 0.5, a quarter 0.25; with ET 0.6 only block (1, 2) itself (1.0) is kept.
  cv::Mat mixed(64, 64, CV_64F, cv::Scalar(0));
  mixed(cv::Rect(32, 16, 32, 32)).setTo(8.0);
  g = region_goodness(mixed, 16, 3, 0.6);
  for (int b = 0; b < 9; ++b) EXPECT_EQ(g.at<float>(0, b), b == 1 * 3 + 2 ? 1.0f : 0.0f) << "block " << b;
}

TEST(NumpyWindowSum, WindowReadInPlaceSumsAsItsFlattenedCopy) {
  // Values over 30 orders of magnitude, so that any change of order shows. The same flattened sequence laid
  // out as windows of several widths (read in place where the width is a multiple of 8) and as a 1 x n row
  // whose width is not (summed from a copy) must give the same bits.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-50, 50);
  for (const auto& [h, w] : {std::pair{32, 32}, {3, 40}, {5, 24}, {16, 8}, {1, 128}, {7, 64}}) {
    std::vector<double> flat(static_cast<std::size_t>(h * w));
    for (auto& v : flat) v = std::ldexp(mantissa(rng), exponent(rng));
    cv::Mat image(h + 3, w + 5, CV_64F, cv::Scalar(7.0));  // the window at (2, 3), other values around it
    for (int i = 0; i < h * w; ++i) image.at<double>(2 + i / w, 3 + i % w) = flat[static_cast<std::size_t>(i)];
    cv::Mat row(1, h * w + 1, CV_64F, cv::Scalar(0.0));  // width h w + 1: not a multiple of 8
    for (int i = 0; i < h * w; ++i) row.at<double>(0, i) = flat[static_cast<std::size_t>(i)];
    EXPECT_EQ(numpy_window_sum(image, 2, 3, h, w), numpy_window_sum(row, 0, 0, 1, h * w)) << h << " x " << w;
  }
}

TEST(NumpyWindowSum, PairwiseOrderOfEightPartialSums) {
  // 1e16 + 1 + ... loses the ones when added in order but the pairwise 8-way split keeps some:
  // numpy gives, for [1e16, 1 x 15] (n=16): r[0] = 1e16 + 1 = 1e16, r[1..7] = 2, total 1e16 + 14.
  cv::Mat row(1, 16, CV_64F, cv::Scalar(1.0));
  row.at<double>(0, 0) = 1e16;
  EXPECT_EQ(numpy_window_sum(row, 0, 0, 1, 16), 1e16 + 14);
  // A 3 x 32 window of ones with 1e16 first: numpy 1.24 gives 1.0000000000000084e+16 (np.sum of the
  // slice b[:, :32] of a 3 x 40 array), not the 1e16 + 92 of summing row by row.
  cv::Mat b(3, 40, CV_64F, cv::Scalar(1.0));
  b.at<double>(0, 0) = 1e16;
  EXPECT_EQ(numpy_window_sum(b, 0, 0, 3, 32), 1.0000000000000084e+16);
}

}  // namespace
}  // namespace vprbench::cohog
