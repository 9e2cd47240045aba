#include <gtest/gtest.h>

#include <cmath>

#include "vprbench/core/error.h"
#include "vprbench/technique/cnn/pooling.h"

namespace vprbench::cnn {
namespace {

// A 1 x C x H x W blob from values listed channel by channel, row by row.
cv::Mat blob(int c, int h, int w, const std::vector<float>& values) {
  const int dims[] = {1, c, h, w};
  cv::Mat m(4, dims, CV_32F);
  std::copy(values.begin(), values.end(), m.ptr<float>());
  return m;
}

TEST(Pooling, AverageMaxGemByHand) {
  // Channel 0: 1 2 / 3 6; channel 1: -1 0 / 0 1.
  const cv::Mat b = blob(2, 2, 2, {1, 2, 3, 6, -1, 0, 0, 1});
  const cv::Mat avg = parse_pooling("gap", "t").apply(b);
  EXPECT_FLOAT_EQ(avg.at<float>(0, 0), 3.0f);
  EXPECT_FLOAT_EQ(avg.at<float>(0, 1), 0.0f);
  const cv::Mat mac = parse_pooling("mac", "t").apply(b);
  EXPECT_FLOAT_EQ(mac.at<float>(0, 0), 6.0f);
  EXPECT_FLOAT_EQ(mac.at<float>(0, 1), 1.0f);
  const cv::Mat gem = parse_pooling("gem:p=3", "t").apply(b);
  EXPECT_NEAR(gem.at<float>(0, 0), std::cbrt((1 + 8 + 27 + 216) / 4.0), 1e-5);
  // Negative values are clamped to eps before the power: (eps^3 + 2 eps^3 + 1) / 4 ~ 1/4.
  EXPECT_NEAR(gem.at<float>(0, 1), std::cbrt(0.25), 1e-5);
  const cv::Mat gem1 = parse_pooling("gem:p=1", "t").apply(blob(1, 1, 2, {2, 4}));
  EXPECT_FLOAT_EQ(gem1.at<float>(0, 0), 3.0f);
  EXPECT_EQ(parse_pooling("gem", "t").p, 3.0);
  const cv::Mat flat = parse_pooling("flatten", "t").apply(b);
  EXPECT_EQ(flat.total(), 8u);
  EXPECT_FLOAT_EQ(flat.at<float>(0, 3), 6.0f);
}

TEST(Pooling, BadNamesAreOneLineErrors) {
  EXPECT_THROW(parse_pooling("median", "cnn"), Error);
  EXPECT_THROW(parse_pooling("gem:q=3", "cnn"), Error);
  EXPECT_THROW(parse_pooling("gem:p=-1", "cnn"), Error);
  EXPECT_THROW(parse_pooling("mac:p=3", "cnn"), Error);
}

TEST(Pooling, RmacOnThreeByThreeListsItsFifteenRegions) {
  // Two channels on 3 x 3. R-MAC with L = 3 on a square map: the global max, then scale 1 (the whole
  // 3 x 3), scale 2 (four 2 x 2 windows at (0,0), (0,1), (1,0), (1,1)), scale 3 (nine 1 x 1 windows);
  // each region's per-channel max vector is L2-normalised and all are summed.
  std::vector<float> v = {1, 5, 2, 0, 3, 4, 7, 1, 2,   // channel 0
                          2, 1, 0, 6, 1, 1, 0, 2, 3};  // channel 1
  const cv::Mat b = blob(2, 3, 3, v);
  auto region = [&](int r0, int c0, int side) {
    double m[2] = {-1e9, -1e9};
    for (int c = 0; c < 2; ++c)
      for (int y = r0; y < r0 + side; ++y)
        for (int x = c0; x < c0 + side; ++x) m[c] = std::max<double>(m[c], v[c * 9 + y * 3 + x]);
    const double n = std::hypot(m[0], m[1]) + 1e-6;
    return std::array<double, 2>{m[0] / n, m[1] / n};
  };
  std::array<double, 2> want{0, 0};
  auto add = [&](std::array<double, 2> r) {
    want[0] += r[0];
    want[1] += r[1];
  };
  add(region(0, 0, 3));
  add(region(0, 0, 3));
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) add(region(y, x, 2));
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) add(region(y, x, 1));
  const cv::Mat got = parse_pooling("rmac", "t").apply(b);
  EXPECT_NEAR(got.at<float>(0, 0), want[0], 1e-5);
  EXPECT_NEAR(got.at<float>(0, 1), want[1], 1e-5);
}

TEST(Pooling, SppOnOtherSizesSplitsEvenly) {
  // One channel, 4 x 4 with value 10 y + x: the level-2 quadrants' maxima are 11, 13, 31, 33.
  std::vector<float> v;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) v.push_back(static_cast<float>(10 * y + x));
  const cv::Mat got = parse_pooling("spp", "t").apply(blob(1, 4, 4, v));
  ASSERT_EQ(got.total(), 30u);
  EXPECT_FLOAT_EQ(got.at<float>(0, 0), 33);
  EXPECT_FLOAT_EQ(got.at<float>(0, 1), 11);
  EXPECT_FLOAT_EQ(got.at<float>(0, 2), 13);
  EXPECT_FLOAT_EQ(got.at<float>(0, 3), 31);
  EXPECT_FLOAT_EQ(got.at<float>(0, 4), 33);
  EXPECT_FLOAT_EQ(got.at<float>(0, 14), 0);  // level 4: single cells
  EXPECT_FLOAT_EQ(got.at<float>(0, 29), 33);
}

TEST(Pooling, NetVladByHand) {
  // C = 2 channels, N = 2 positions: x1 = (3, 4) -> (0.6, 0.8), x2 = (0, 2) -> (0, 1) after L2.
  // K = 2 clusters c1 = (1, 0), c2 = (0, 1); assignment logits w.x + b with w = I, b = (0, 0).
  const cv::Mat b = blob(2, 1, 2, {3, 0, 4, 2});
  const cv::Mat centroids = (cv::Mat_<float>(2, 2) << 1, 0, 0, 1);
  const cv::Mat weights = (cv::Mat_<float>(2, 2) << 1, 0, 0, 1);
  const cv::Mat bias = (cv::Mat_<float>(1, 2) << 0, 0);
  const double x[2][2] = {{0.6, 0.8}, {0.0, 1.0}};
  double a[2][2];  // a[n][k]
  for (int n = 0; n < 2; ++n) {
    const double e0 = std::exp(x[n][0]), e1 = std::exp(x[n][1]);
    a[n][0] = e0 / (e0 + e1);
    a[n][1] = e1 / (e0 + e1);
  }
  const double c[2][2] = {{1, 0}, {0, 1}};
  double v[2][2] = {};
  for (int k = 0; k < 2; ++k)
    for (int d = 0; d < 2; ++d)
      for (int n = 0; n < 2; ++n) v[k][d] += a[n][k] * (x[n][d] - c[k][d]);
  for (auto& row : v) {
    const double norm = std::hypot(row[0], row[1]);
    row[0] /= norm;
    row[1] /= norm;
  }
  // After intra-normalisation the flat vector has norm sqrt(2).
  Pooling p;
  p.kind = Pooling::Kind::kNetVlad;
  p.centroids = centroids;
  p.assign_weights = weights;
  p.assign_bias = bias;
  const cv::Mat got = p.apply(b);
  ASSERT_EQ(got.total(), 4u);
  for (int k = 0; k < 2; ++k)
    for (int d = 0; d < 2; ++d) EXPECT_NEAR(got.at<float>(0, k * 2 + d), v[k][d] / std::sqrt(2.0), 1e-6);
  p.centroids = cv::Mat::zeros(2, 3, CV_32F);
  EXPECT_THROW(p.apply(b), Error);
}

}  // namespace
}  // namespace vprbench::cnn
