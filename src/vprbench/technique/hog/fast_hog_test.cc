#include "vprbench/technique/hog/fast_hog.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/io/image_io.h"
#include "vprbench/technique/hog/hog.h"
#include "vprbench/testing/create_as.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

// The oracle throughout is OpenCV's own HOGDescriptor, built as HogTechnique builds it.
struct HogShape {
  int size, block, stride, cell, bins;
};

std::string shape_name(const HogShape& s) {
  std::string name = "size=";
  name.append(std::to_string(s.size)).append(",block=").append(std::to_string(s.block));
  name.append(",stride=").append(std::to_string(s.stride)).append(",cell=").append(std::to_string(s.cell));
  name.append(",bins=").append(std::to_string(s.bins));
  return name;
}

std::vector<float> opencv_hog(const cv::Mat& image, const HogShape& s) {
  const cv::HOGDescriptor hog(cv::Size(s.size, s.size), cv::Size(s.block, s.block), cv::Size(s.stride, s.stride),
                              cv::Size(s.cell, s.cell), s.bins);
  std::vector<float> values;
  hog.compute(image, values);
  return values;
}

// Largest |ours - OpenCV's| over the descriptor (NaN when one side is NaN and the other is not).
double max_diff_to_opencv(const cv::Mat& image, const HogShape& s, FastHog::Path path) {
  const FastHog fast(s.size, s.block, s.stride, s.cell, s.bins);
  EXPECT_TRUE(fast.supported()) << shape_name(s);
  const std::vector<float> expected = opencv_hog(image, s);
  EXPECT_EQ(fast.dims(), expected.size()) << shape_name(s);
  std::vector<float> got(fast.dims(), -1.f);
  fast.compute(image, got.data(), path);
  double worst = 0;
  for (std::size_t i = 0; i < std::min(got.size(), expected.size()); ++i) {
    if (std::isnan(got[i]) != std::isnan(expected[i])) return std::nan("");
    if (!std::isnan(got[i])) worst = std::max(worst, std::fabs(static_cast<double>(got[i]) - expected[i]));
  }
  return worst;
}

cv::Mat noise_image(int size, int low, int high, unsigned seed) {
  cv::Mat image(size, size, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(image, cv::RNG::UNIFORM, low, high);
  return image;
}

// Smooth ramps in the three channels, different directions (no ties, every angle).
cv::Mat gradient_image(int size) {
  cv::Mat image(size, size, CV_8UC3);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double u = static_cast<double>(x) / size, v = static_cast<double>(y) / size;
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(255 * u), cv::saturate_cast<uchar>(255 * v),
                                            cv::saturate_cast<uchar>(127 + 120 * std::sin(9 * u + 5 * v)));
    }
  return image;
}

// The parameter sets of the brief plus shapes that reach the corner cases: a width that is not a multiple
// of 4 (OpenCV's scalar tail and its other tie rule), one below 32 (cartToPolar's scalar atan), one over
// 1024 with a short last chunk, several cells per block, bins above 16 (the scalar path only), stride
// above the cell, and a block of 4 values.
const std::vector<HogShape> kShapes = {
    {512, 16, 8, 16, 9},  {512, 32, 16, 16, 9}, {512, 16, 8, 16, 6}, {512, 16, 8, 8, 9},  {64, 16, 8, 16, 9},
    {16, 16, 8, 16, 9},   {35, 5, 5, 5, 4},     {70, 16, 6, 8, 5},   {123, 3, 12, 3, 20}, {24, 8, 4, 4, 9},
    {1040, 16, 8, 16, 9}, {99, 9, 9, 3, 7},     {40, 8, 16, 8, 4},   {47, 15, 16, 5, 9},
};

constexpr double kFastHogTolerance = 1e-6;

TEST(FastHog, NoiseMatchesOpenCVForEveryShapeAndPath) {
  for (const HogShape& s : kShapes) {
    const cv::Mat image = noise_image(s.size, 0, 256, 7);
    for (const auto path : {FastHog::Path::kBest, FastHog::Path::kScalar}) {
      const double diff = max_diff_to_opencv(image, s, path);
      std::printf("[ fast_hog ] noise %-40s %s max |diff| %.3g\n", shape_name(s).c_str(),
                  path == FastHog::Path::kBest ? "best  " : "scalar", diff);
      EXPECT_LE(diff, kFastHogTolerance) << shape_name(s);
    }
  }
}

// Values 0..3 make many pixels whose channels tie on squared magnitude with different directions: the
// chosen channel (OpenCV's two tie rules) decides the bins.
TEST(FastHog, LowContrastNoiseWithManyTiesMatchesOpenCV) {
  for (const HogShape& s : kShapes) {
    const cv::Mat image = noise_image(s.size, 0, 4, 11);
    for (const auto path : {FastHog::Path::kBest, FastHog::Path::kScalar}) {
      const double diff = max_diff_to_opencv(image, s, path);
      EXPECT_LE(diff, kFastHogTolerance) << shape_name(s) << (path == FastHog::Path::kBest ? " best" : " scalar");
    }
  }
}

TEST(FastHog, SmoothGradientsMatchOpenCV) {
  for (const HogShape& s : kShapes) {
    const cv::Mat image = gradient_image(s.size);
    for (const auto path : {FastHog::Path::kBest, FastHog::Path::kScalar})
      EXPECT_LE(max_diff_to_opencv(image, s, path), kFastHogTolerance) << shape_name(s);
  }
}

TEST(FastHog, FlatImageGivesZerosAsOpenCV) {
  const HogShape s{512, 16, 8, 16, 9};
  const cv::Mat flat(512, 512, CV_8UC3, cv::Scalar(40, 90, 200));
  const std::vector<float> expected = opencv_hog(flat, s);
  // No gradient anywhere: OpenCV's L2Hys divides 0 by (0 + 0.1 n) and then by 1e-3, so zeros, not NaN.
  EXPECT_TRUE(std::all_of(expected.begin(), expected.end(), [](float v) { return v == 0.f; }));
  const FastHog fast(s.size, s.block, s.stride, s.cell, s.bins);
  for (const auto path : {FastHog::Path::kBest, FastHog::Path::kScalar}) {
    std::vector<float> got(fast.dims(), -1.f);
    fast.compute(flat, got.data(), path);
    EXPECT_TRUE(std::all_of(got.begin(), got.end(), [](float v) { return v == 0.f; }));
  }
}

TEST(FastHog, ARoiImageIsReadThroughItsStep) {
  // A view into a larger image: rows are a step apart, and the border is the view's own, reflected inside
  // it (OpenCV would read the pixels around the view; encode always passes a whole image).
  const cv::Mat big = noise_image(80, 0, 256, 3);
  const cv::Mat view = big(cv::Rect(5, 7, 64, 64));
  const HogShape s{64, 16, 8, 16, 9};
  const FastHog fast(s.size, s.block, s.stride, s.cell, s.bins);
  std::vector<float> got(fast.dims());
  fast.compute(view, got.data());
  const std::vector<float> expected = opencv_hog(view.clone(), s);
  double worst = 0;
  for (std::size_t i = 0; i < got.size(); ++i) worst = std::max(worst, std::fabs(double(got[i]) - expected[i]));
  EXPECT_LE(worst, kFastHogTolerance);
}

TEST(FastHog, ShortBlockHistogramsAreLeftToOpenCV) {
  EXPECT_FALSE(FastHog(64, 16, 8, 16, 1).supported());  // 1 value per block
  EXPECT_FALSE(FastHog(64, 16, 8, 16, 3).supported());  // 3
  EXPECT_TRUE(FastHog(64, 16, 8, 16, 4).supported());
  EXPECT_TRUE(FastHog(64, 16, 8, 8, 1).supported());  // 4 cells x 1 bin
  EXPECT_FALSE(FastHog(64, 16, 8, 16, 256).supported());
  // The AVX-512 code keeps a block's bins in one 16-lane register and needs two different bins per pixel.
  EXPECT_FALSE(FastHog(64, 16, 8, 16, 17).vectorised());
  EXPECT_FALSE(FastHog(64, 16, 8, 8, 1).vectorised());
  std::vector<float> out(64);
  const cv::Mat image = noise_image(64, 0, 256, 1);
  EXPECT_NE(testing::error_of([&] { FastHog(64, 16, 8, 16, 1).compute(image, out.data()); }).find("left to OpenCV"),
            std::string::npos);
}

TEST(FastHog, WrongImageIsOneClearError) {
  const FastHog fast(64, 16, 8, 16, 9);
  std::vector<float> out(fast.dims());
  const cv::Mat gray(64, 64, CV_8UC1, cv::Scalar(0));
  const cv::Mat small(32, 32, CV_8UC3, cv::Scalar(0));
  EXPECT_EQ(testing::error_of([&] { fast.compute(gray, out.data()); }),
            "hog: FastHog needs an 8-bit BGR image of 64 x 64 pixels");
  EXPECT_EQ(testing::error_of([&] { fast.compute(small, out.data()); }),
            "hog: FastHog needs an 8-bit BGR image of 64 x 64 pixels");
}

// The technique: encode is the resize and then our HOG; grey images still go through cv::HOGDescriptor.
double technique_max_diff(const std::string& spec, const cv::Mat& image, const HogShape& s) {
  auto hog = testing::create_as<HogTechnique>(spec);
  const Descriptor d = hog->encode(image);
  cv::Mat resized;
  cv::resize(image, resized, cv::Size(s.size, s.size), 0, 0, cv::INTER_LINEAR);
  const std::vector<float> expected = opencv_hog(resized, s);
  EXPECT_EQ(d.values.total(), expected.size());
  double worst = 0;
  for (std::size_t i = 0; i < expected.size(); ++i)
    worst = std::max(worst, std::fabs(static_cast<double>(d.values.ptr<float>()[i]) - expected[i]));
  return worst;
}

TEST(FastHog, TechniqueEncodeMatchesOpenCV) {
  const cv::Mat image = noise_image(300, 0, 256, 5)(cv::Rect(0, 0, 200, 150)).clone();
  EXPECT_LE(technique_max_diff("hog", image, {512, 16, 8, 16, 9}), kFastHogTolerance);
  EXPECT_LE(technique_max_diff("hog:block=32,stride=16", image, {512, 32, 16, 16, 9}), kFastHogTolerance);
  cv::Mat gray;
  cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(technique_max_diff("hog:size=64", gray, {64, 16, 8, 16, 9}), 0.0);  // grey: OpenCV's own
}

TEST(FastHog, CorridorMatchesOpenCVOnEveryImage) {
  VPRBENCH_REQUIRE_SHARED(dataset_dir, "datasets/corridor");
  const Dataset dataset = load_dataset(dataset_dir);
  std::vector<std::filesystem::path> images = dataset.query_images;
  images.insert(images.end(), dataset.ref_images.begin(), dataset.ref_images.end());
  const HogShape s{512, 16, 8, 16, 9};
  double worst = 0;
  for (const auto& path : images) {
    cv::Mat resized;
    cv::resize(read_image_bgr(path), resized, cv::Size(s.size, s.size), 0, 0, cv::INTER_LINEAR);
    worst = std::max(worst, max_diff_to_opencv(resized, s, FastHog::Path::kBest));
  }
  std::printf("[ fast_hog ] corridor: %zu images, max |diff| to OpenCV %.3g\n", images.size(), worst);
  EXPECT_EQ(images.size(), 222u);
  EXPECT_LE(worst, kFastHogTolerance);
}

}  // namespace
}  // namespace vprbench
