#include "vprbench/technique/cohog/region_goodness_screen.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vprbench/io/image_io.h"
#include "vprbench/technique/cohog/entropy_map.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::cohog {
namespace {

// The oracle: CoHOG's goodness the exact way (RankEntropy, itself tested against scikit-image; cv::resize to the
// HOG image; numpy's window sums), as CohogTechnique::encode computed it before the screen.
cv::Mat exact_goodness(const cv::Mat& small, int size, int cell, int radius, double threshold) {
  cv::Mat full;
  cv::resize(RankEntropy(radius).apply(small), full, cv::Size(size, size), 0, 0, cv::INTER_LINEAR);
  return region_goodness(full, cell, size / cell - 1, threshold);
}

// The entropy-sized image encode makes from a BGR picture: grey, resized to size, then to entropy_size.
cv::Mat entropy_input(const cv::Mat& bgr, int size, int entropy_size) {
  cv::Mat gray, resized, small;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::resize(gray, resized, cv::Size(size, size), 0, 0, cv::INTER_LINEAR);
  cv::resize(resized, small, cv::Size(entropy_size, entropy_size), 0, 0, cv::INTER_LINEAR);
  return small;
}

// Images of every kind of texture: noise, few grey levels, smooth ramps, flat, and blobs.
std::vector<cv::Mat> synthetic_images(int side) {
  std::vector<cv::Mat> out;
  std::mt19937 rng(7);
  for (int levels : {256, 16, 3, 2}) {
    cv::Mat m(side, side, CV_8U);
    std::uniform_int_distribution<int> pick(0, levels - 1);
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x) m.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(pick(rng) * 255 / levels);
    out.push_back(m);
  }
  cv::Mat ramp(side, side, CV_8U);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) ramp.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>((x * 3 + y) % 256);
  out.push_back(ramp);
  out.emplace_back(side, side, CV_8U, cv::Scalar(90));
  cv::Mat blobs(side, side, CV_8U, cv::Scalar(20));
  for (int k = 0; k < 6; ++k)
    cv::circle(blobs, {static_cast<int>(rng() % side), static_cast<int>(rng() % side)}, 4 + k * 3,
               cv::Scalar(60 + 30 * k), -1);
  cv::Mat noise(side, side, CV_8U);
  cv::randn(noise, 0, 12);
  out.push_back(blobs + noise);
  return out;
}

TEST(RegionGoodnessScreen, FastEntropyIsWithinItsBoundOfTheExactOne) {
  for (int radius : {0, 1, 5, 12})
    for (const cv::Mat& image : synthetic_images(100)) {
      const RegionGoodnessScreen screen(512, 16, 31, 100, radius, 0.4);
      const cv::Mat fast = screen.fast_entropy(image);
      const cv::Mat exact = RankEntropy(radius).apply(image);
      double worst = 0;
      cv::minMaxLoc(cv::abs(fast - exact), nullptr, &worst);
      EXPECT_LE(worst, 6e-13) << "radius " << radius;  // the bound worked out in region_goodness_screen.cc
    }
}

TEST(RegionGoodnessScreen, DecidesEveryBlockAsTheExactPathOnSyntheticImages) {
  struct Grid {
    int size, cell, entropy_size, radius;
  };
  // The defaults, a size that is not a multiple of the cell (cut windows), and a small entropy image.
  for (const Grid g : {Grid{512, 16, 100, 5}, Grid{200, 24, 100, 5}, Grid{96, 8, 40, 3}})
    for (double threshold : {0.0, 0.1, 0.3, 0.4, 0.55, 0.7, 1.0})
      for (const cv::Mat& image : synthetic_images(g.entropy_size)) {
        const RegionGoodnessScreen screen(g.size, g.cell, g.size / g.cell - 1, g.entropy_size, g.radius, threshold);
        const cv::Mat fast = screen.goodness(image);
        const cv::Mat exact = exact_goodness(image, g.size, g.cell, g.radius, threshold);
        ASSERT_EQ(fast.size(), exact.size());
        EXPECT_EQ(cv::countNonZero(fast != exact), 0) << "size " << g.size << ", threshold " << threshold;
      }
}

TEST(RegionGoodnessScreen, AWindowAtTheThresholdIsLeftToTheExactPath) {
  const cv::Mat image = synthetic_images(100)[6];
  // One window's exact local value, as region_goodness computes it; a threshold equal to it (kept: >=) and one
  // a hair above it (dropped) are both within the margin.
  cv::Mat full;
  cv::resize(RankEntropy(5).apply(image), full, cv::Size(512, 512), 0, 0, cv::INTER_LINEAR);
  const int a = 12, b = 17;
  const double local = numpy_window_sum(full, a * 16, b * 16, 32, 32) / (8.0 * 16 * 4 * 16);
  for (const double threshold : {local, std::nextafter(local, 2.0)}) {
    const RegionGoodnessScreen screen(512, 16, 31, 100, 5, threshold);
    bool exact_path = false;
    const cv::Mat fast = screen.goodness(image, &exact_path);
    EXPECT_TRUE(exact_path);
    const cv::Mat exact = exact_goodness(image, 512, 16, 5, threshold);
    EXPECT_EQ(cv::countNonZero(fast != exact), 0);
    EXPECT_EQ(fast.at<float>(0, a * 31 + b), threshold == local ? 1.0f : 0.0f);
  }
  // Away from every window, the screen decides alone.
  bool exact_path = true;
  RegionGoodnessScreen(512, 16, 31, 100, 5, 0.4).goodness(synthetic_images(100)[0], &exact_path);
  EXPECT_FALSE(exact_path);
}

// Every image of the two real datasets at hand, at the default parameters: the goodness CoHOG keeps is the
// exact path's, block for block.
TEST(RegionGoodnessScreen, DecidesEveryBlockAsTheExactPathOnCorridorAndGardens) {
  VPRBENCH_REQUIRE_SHARED(datasets, "datasets");
  const RegionGoodnessScreen screen(512, 16, 31, 100, 5, 0.4);
  int images = 0, exact_runs = 0;
  for (const char* name : {"corridor", "gardenspoint_day_cohog_thumbs"})
    for (const char* side : {"query", "ref"}) {
      const std::filesystem::path folder = datasets / name / side;
      if (!std::filesystem::is_directory(folder)) continue;
      for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        if (entry.path().extension() != ".jpg" && entry.path().extension() != ".png") continue;
        const cv::Mat bgr = read_image_bgr(entry.path());
        const cv::Mat small = entropy_input(bgr, 512, 100);
        bool exact_path = false;
        const cv::Mat fast = screen.goodness(small, &exact_path);
        exact_runs += exact_path ? 1 : 0;
        ++images;
        EXPECT_EQ(cv::countNonZero(fast != exact_goodness(small, 512, 16, 5, 0.4)), 0) << entry.path();
      }
    }
  EXPECT_GT(images, 600);
  std::printf("[ screen ] %d images, %d needed the exact path\n", images, exact_runs);
}

}  // namespace
}  // namespace vprbench::cohog
