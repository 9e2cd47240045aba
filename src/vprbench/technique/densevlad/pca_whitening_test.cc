#include "vprbench/technique/densevlad/pca_whitening.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"

namespace vprbench::densevlad {
namespace {

// Covariance (divided by N - 1) of the whitened training vectors.
cv::Mat whitened_covariance(const PcaWhitening& w, const cv::Mat& samples) {
  cv::Mat y(samples.rows, w.output_dims(), CV_64F);
  for (int i = 0; i < samples.rows; ++i) w.apply(samples.row(i)).convertTo(y.row(i), CV_64F);
  cv::Mat mean;
  cv::reduce(y, mean, 0, cv::REDUCE_AVG, CV_64F);
  for (int i = 0; i < y.rows; ++i) y.row(i) -= mean;
  return y.t() * y / (samples.rows - 1);
}

cv::Mat correlated_samples(int n, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal;
  cv::Mat z(n, d, CV_32F), mix(d, d, CV_32F);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) z.at<float>(i, j) = normal(rng);
  for (int i = 0; i < d; ++i)
    for (int j = 0; j < d; ++j) mix.at<float>(i, j) = normal(rng) * static_cast<float>(j + 1);
  cv::Mat x = z * mix;
  x += cv::Scalar(3.0);
  return x;
}

// Four points (+-2, 0), (0, +-1): mean 0, covariance diag(8/3, 2/3) (N - 1 = 3), worked by hand.
TEST(PcaWhitening, HandWorkedAxes) {
  const float data[] = {2, 0, -2, 0, 0, 1, 0, -1};
  const cv::Mat samples(4, 2, CV_32F, const_cast<float*>(data));
  const PcaFitResult fit = fit_pca_whitening(samples, 2);
  const PcaWhitening& w = fit.whitening;
  ASSERT_EQ(w.output_dims(), 2);
  EXPECT_TRUE(fit.note.empty());
  EXPECT_NEAR(w.eigenvalues[0], 8.0 / 3, 1e-5);
  EXPECT_NEAR(w.eigenvalues[1], 2.0 / 3, 1e-5);
  // Signs fixed: the largest entry of each component is positive.
  EXPECT_NEAR(w.components.at<float>(0, 0), 1, 1e-6);
  EXPECT_NEAR(w.components.at<float>(0, 1), 0, 1e-6);
  EXPECT_NEAR(w.components.at<float>(1, 1), 1, 1e-6);
  const cv::Mat y = w.apply(samples.row(0));  // (2, 0) / sqrt(8/3) = (sqrt(1.5), 0)
  EXPECT_NEAR(y.at<float>(0), std::sqrt(1.5), 1e-5);
  EXPECT_NEAR(y.at<float>(1), 0, 1e-6);
  const cv::Mat y2 = w.apply(samples.row(2));  // (0, 1) / sqrt(2/3)
  EXPECT_NEAR(y2.at<float>(1), std::sqrt(1.5), 1e-5);
}

TEST(PcaWhitening, WhitenedTrainingSetHasIdentityCovariance) {
  const cv::Mat x = correlated_samples(400, 6, 1);
  const PcaFitResult fit = fit_pca_whitening(x, 6);
  ASSERT_EQ(fit.whitening.output_dims(), 6);
  const cv::Mat cov = whitened_covariance(fit.whitening, x);
  EXPECT_LT(cv::norm(cov - cv::Mat::eye(6, 6, CV_64F), cv::NORM_INF), 1e-3);
  for (int i = 1; i < 6; ++i) EXPECT_GE(fit.whitening.eigenvalues[i - 1], fit.whitening.eigenvalues[i]);
}

TEST(PcaWhitening, TruncatesToAskedDims) {
  const cv::Mat x = correlated_samples(300, 8, 2);
  const PcaFitResult all = fit_pca_whitening(x, 8);
  const PcaFitResult top = fit_pca_whitening(x, 3);
  ASSERT_EQ(top.whitening.output_dims(), 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(top.whitening.eigenvalues[i], all.whitening.eigenvalues[i], 1e-4 * all.whitening.eigenvalues[i]);
    EXPECT_NEAR(std::abs(top.whitening.components.row(i).dot(all.whitening.components.row(i))), 1, 1e-4);
  }
}

// Fewer vectors than dims: centred data span N - 1 directions, so only those are kept, and the note says so.
TEST(PcaWhitening, FewerSamplesThanDimsKeepsNMinusOne) {
  const cv::Mat x = correlated_samples(10, 50, 3);
  const PcaFitResult fit = fit_pca_whitening(x, 40);
  ASSERT_EQ(fit.whitening.output_dims(), 9);
  EXPECT_NE(fit.note.find("kept 9 of the 40"), std::string::npos) << fit.note;
  const cv::Mat cov = whitened_covariance(fit.whitening, x);
  EXPECT_LT(cv::norm(cov - cv::Mat::eye(9, 9, CV_64F), cv::NORM_INF), 1e-3);
  // Unit, mutually orthogonal components.
  const cv::Mat u = fit.whitening.components;
  cv::Mat gram;
  cv::Mat u64;
  u.convertTo(u64, CV_64F);
  gram = u64 * u64.t();
  EXPECT_LT(cv::norm(gram - cv::Mat::eye(9, 9, CV_64F), cv::NORM_INF), 1e-4);
}

// Shrinkage adds shrink x mean variance to each variance: (8/3, 2/3) has mean 5/3.
TEST(PcaWhitening, ShrinkageAddsTheMeanVariance) {
  const float data[] = {2, 0, -2, 0, 0, 1, 0, -1};
  PcaWhitening w = fit_pca_whitening(cv::Mat(4, 2, CV_32F, const_cast<float*>(data)), 2).whitening;
  shrink_whitening(w, 0.5);
  EXPECT_NEAR(w.eigenvalues[0], 8.0 / 3 + 5.0 / 6, 1e-5);
  EXPECT_NEAR(w.eigenvalues[1], 2.0 / 3 + 5.0 / 6, 1e-5);
  PcaWhitening same = w;
  shrink_whitening(same, 0);
  EXPECT_EQ(same.eigenvalues, w.eigenvalues);
}

TEST(PcaWhitening, RejectsDegenerateInput) {
  EXPECT_THROW(fit_pca_whitening(cv::Mat::ones(1, 4, CV_32F), 2), Error);
  EXPECT_THROW(fit_pca_whitening(cv::Mat::ones(5, 4, CV_32F), 2), Error);  // all identical
  EXPECT_THROW(fit_pca_whitening(correlated_samples(5, 4, 4), 0), Error);
}

}  // namespace
}  // namespace vprbench::densevlad
