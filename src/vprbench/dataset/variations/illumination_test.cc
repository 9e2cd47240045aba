// Illumination changes against what they are defined to do, checked with the sRGB formula written out
// here and with published colorimetry (CIE illuminant A), not with values the code printed.
#include "vprbench/dataset/variations/illumination.h"

#include <cmath>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"

namespace vprbench {
namespace {

// IEC 61966-2-1, written out independently of the code under test.
double to_linear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

cv::Mat flat(int value, int rows = 40, int cols = 60) { return cv::Mat(rows, cols, CV_8UC3, cv::Scalar::all(value)); }

double mean_of(const cv::Mat& bgr, cv::Rect roi) { return cv::mean(bgr(roi))[0]; }

TEST(Illumination, SrgbTransferFunctionMatchesTheStandard) {
  EXPECT_NEAR(srgb_to_linear(0.5), 0.214041, 1e-6);
  EXPECT_NEAR(srgb_to_linear(0.02), 0.02 / 12.92, 1e-12);
  for (const double v : {0.0, 0.01, 0.3, 0.7, 1.0}) EXPECT_NEAR(linear_to_srgb(srgb_to_linear(v)), v, 1e-12);
}

TEST(Illumination, OneStopMoreExposureDoublesTheLinearIntensity) {
  for (const int value : {40, 90, 150}) {  // 2 x linear stays below 1 for these
    const cv::Mat out = apply_exposure(flat(value), 1.0);
    const double ratio = to_linear(out.at<cv::Vec3b>(0, 0)[0] / 255.0) / to_linear(value / 255.0);
    EXPECT_NEAR(ratio, 2.0, 0.03) << value;  // one 8-bit level of rounding
  }
  const cv::Mat darker = apply_exposure(flat(150), -2.0);
  EXPECT_NEAR(to_linear(darker.at<cv::Vec3b>(0, 0)[0] / 255.0) / to_linear(150 / 255.0), 0.25, 0.01);
  EXPECT_EQ(apply_exposure(flat(250), 3.0).at<cv::Vec3b>(0, 0)[0], 255);  // clipped
  cv::Mat image(20, 20, CV_8UC3);
  cv::randu(image, 0, 255);
  EXPECT_EQ(cv::norm(apply_exposure(image, 0.0), image, cv::NORM_INF), 0);
}

TEST(Illumination, GammaOneIsTheIdentityAndGammaTwoSquares) {
  cv::Mat image(20, 20, CV_8UC3);
  cv::randu(image, 0, 255);
  EXPECT_EQ(cv::norm(apply_gamma(image, 1.0), image, cv::NORM_INF), 0);
  // 255 * (128 / 255)^2 = 64.25.
  EXPECT_EQ(apply_gamma(flat(128), 2.0).at<cv::Vec3b>(0, 0)[0], 64);
  EXPECT_THROW(apply_gamma(image, 0.0), Error);
}

TEST(Illumination, BlackBodyChromaticityMatchesPublishedValues) {
  // CIE standard illuminant A is a black body at 2856 K: x = 0.44757, y = 0.40745.
  const cv::Vec2d a = planckian_chromaticity(2856);
  EXPECT_NEAR(a[0], 0.44757, 1e-3);
  EXPECT_NEAR(a[1], 0.40745, 1e-3);
  EXPECT_THROW(planckian_chromaticity(1000), Error);
  EXPECT_THROW(planckian_chromaticity(30000), Error);
}

TEST(Illumination, ColourTemperatureGainsAreOneAt6500AndWarmBelow) {
  const cv::Vec3d neutral = colour_temperature_gains(6500);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(neutral[c], 1.0, 1e-12);
  const cv::Vec3d warm = colour_temperature_gains(3000);  // B, G, R
  EXPECT_GT(warm[2], warm[1]);
  EXPECT_GT(warm[1], warm[0]);
  const cv::Vec3d cool = colour_temperature_gains(10000);
  EXPECT_GT(cool[0], cool[2]);
  for (const cv::Vec3d& g : {warm, cool})  // a grey keeps its luminance
    EXPECT_NEAR(0.2126 * g[2] + 0.7152 * g[1] + 0.0722 * g[0], 1.0, 1e-12);
  const cv::Mat out = apply_colour_temperature(flat(128), 3000);
  const cv::Vec3b p = out.at<cv::Vec3b>(0, 0);
  EXPECT_GT(p[2], 128);  // redder
  EXPECT_LT(p[0], 128);  // less blue
}

TEST(Illumination, NoiseHasTheStatedSignalToNoiseRatio) {
  const cv::Mat image = flat(128, 200, 200);
  for (const double snr_db : {20.0, 30.0}) {
    const cv::Mat noisy = add_sensor_noise(image, snr_db, 7);
    cv::Mat diff;
    cv::subtract(noisy, image, diff, cv::noArray(), CV_64F);
    const double noise_power = cv::mean(diff.mul(diff))[0];
    // Signal power 128^2; 120000 draws measure the noise power to about 0.4%, i.e. 0.02 dB.
    const double measured_db = 10 * std::log10(128.0 * 128.0 / noise_power);
    EXPECT_NEAR(measured_db, snr_db, 0.1) << snr_db;
    EXPECT_NEAR(cv::mean(diff)[0], 0.0, 0.1);
  }
}

TEST(Illumination, NoiseIsFixedBySeed) {
  const cv::Mat image = flat(100, 30, 30);
  const cv::Mat a = add_sensor_noise(image, 20, 1), b = add_sensor_noise(image, 20, 1);
  const cv::Mat c = add_sensor_noise(image, 20, 2);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0);
  EXPECT_EQ(image_noise_seed(1, "A/noise_01.png"), image_noise_seed(1, "A/noise_01.png"));
  EXPECT_NE(image_noise_seed(1, "A/noise_01.png"), image_noise_seed(1, "B/noise_01.png"));
  EXPECT_NE(image_noise_seed(1, "A/noise_01.png"), image_noise_seed(2, "A/noise_01.png"));
}

TEST(Illumination, ALightFromTheCameraChangesNothing) {
  cv::Mat image(30, 40, CV_8UC3);
  cv::randu(image, 0, 255);
  for (const double relief : {0.0, 2.0}) {
    SurfaceModel surface;
    surface.relief = relief;
    EXPECT_EQ(cv::norm(apply_directional_light(image, {123, 90}, surface), image, cv::NORM_INF), 0) << relief;
  }
}

TEST(Illumination, ADirectionalLightBrightensTheSideFacingIt) {
  const cv::Mat image = flat(128, 60, 80);
  const cv::Rect left(0, 0, 40, 60), right(40, 0, 40, 60), top(0, 0, 80, 30), bottom(0, 30, 80, 30);
  // The tunnel's right-hand side faces left: a light from the left (azimuth 180) lights it.
  const cv::Mat from_left = apply_directional_light(image, {180, 30}, SurfaceModel{});
  EXPECT_GT(mean_of(from_left, right), mean_of(from_left, left) + 10);
  const cv::Mat from_right = apply_directional_light(image, {0, 30}, SurfaceModel{});
  EXPECT_GT(mean_of(from_right, left), mean_of(from_right, right) + 10);
  // The floor (bottom) faces up: a light from above (azimuth 90) lights it.
  const cv::Mat from_above = apply_directional_light(image, {90, 30}, SurfaceModel{});
  EXPECT_GT(mean_of(from_above, bottom), mean_of(from_above, top) + 10);
  // Symmetric about the vertical axis: the centre column is lit alike from left and right.
  EXPECT_NEAR(from_left.at<cv::Vec3b>(30, 39)[0], from_right.at<cv::Vec3b>(30, 40)[0], 1);
}

}  // namespace
}  // namespace vprbench
