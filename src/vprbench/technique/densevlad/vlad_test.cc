#include "vprbench/technique/densevlad/vlad.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "vprbench/technique/densevlad/nearest_word_kernel.h"

namespace vprbench::densevlad {
namespace {

cv::Mat rows(std::initializer_list<std::initializer_list<float>> values) {
  cv::Mat m(static_cast<int>(values.size()), static_cast<int>(values.begin()->size()), CV_32F);
  int r = 0;
  for (const auto& row : values) {
    int c = 0;
    for (const float v : row) m.at<float>(r, c++) = v;
    ++r;
  }
  return m;
}

// Two words in 2-D, worked by hand:
//   c0 = (0, 0), c1 = (10, 0); x = (1, 1), (2, -1) -> word 0; (11, 2) -> word 1.
//   residual sums: v0 = (1,1) + (2,-1) = (3, 0); v1 = (11,2) - (10,0) = (1, 2).
//   intra-normalised: v0 = (1, 0), v1 = (1, 2) / sqrt(5); then the whole row / sqrt(2).
TEST(Vlad, HandWorkedTwoWords) {
  const cv::Mat centroids = rows({{0, 0}, {10, 0}});
  const cv::Mat x = rows({{1, 1}, {2, -1}, {11, 2}});
  EXPECT_EQ(assign_to_nearest(x, centroids), (std::vector<int>{0, 0, 1}));

  VladAccumulator acc(centroids);
  acc.add(x.rowRange(0, 2));  // two batches, as with two SIFT scales
  acc.add(x.rowRange(2, 3));
  EXPECT_EQ(acc.counts(), (std::vector<long>{2, 1}));
  const cv::Mat raw = acc.raw();
  ASSERT_EQ(raw.cols, 4);
  EXPECT_FLOAT_EQ(raw.at<float>(0), 3);
  EXPECT_FLOAT_EQ(raw.at<float>(1), 0);
  EXPECT_FLOAT_EQ(raw.at<float>(2), 1);
  EXPECT_FLOAT_EQ(raw.at<float>(3), 2);

  const cv::Mat v = normalized_vlad(acc, 2);
  EXPECT_NEAR(v.at<float>(0), 1 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(v.at<float>(1), 0, 1e-6);
  EXPECT_NEAR(v.at<float>(2), 1 / std::sqrt(10.0), 1e-6);
  EXPECT_NEAR(v.at<float>(3), 2 / std::sqrt(10.0), 1e-6);
}

TEST(Vlad, EmptyWordStaysZero) {
  const cv::Mat centroids = rows({{0, 0}, {10, 0}});
  VladAccumulator acc(centroids);
  acc.add(rows({{1, 3}}));
  const cv::Mat v = normalized_vlad(acc, 2);
  EXPECT_NEAR(v.at<float>(0), 1 / std::sqrt(10.0), 1e-6);
  EXPECT_NEAR(v.at<float>(1), 3 / std::sqrt(10.0), 1e-6);
  EXPECT_EQ(v.at<float>(2), 0);
  EXPECT_EQ(v.at<float>(3), 0);
}

TEST(Vlad, NoDescriptorsGiveZeroVector) {
  const cv::Mat centroids = rows({{0, 0}, {10, 0}});
  VladAccumulator acc(centroids);
  acc.add(cv::Mat(0, 2, CV_32F));
  EXPECT_EQ(cv::countNonZero(normalized_vlad(acc, 2)), 0);
}

TEST(Vlad, IntraNormalizationScalesEachBlock) {
  cv::Mat v = rows({{3, 4, 0, 0, -5, 0}});
  intra_normalize(v, 3);
  EXPECT_FLOAT_EQ(v.at<float>(0), 0.6f);
  EXPECT_FLOAT_EQ(v.at<float>(1), 0.8f);
  EXPECT_EQ(v.at<float>(2), 0);
  EXPECT_EQ(v.at<float>(3), 0);
  EXPECT_FLOAT_EQ(v.at<float>(4), -1);
  EXPECT_EQ(v.at<float>(5), 0);
  // After intra-normalisation a burst (many descriptors on one word) weighs no more than one descriptor.
  cv::Mat burst = rows({{30, 40, 1, 0}});
  intra_normalize(burst, 2);
  EXPECT_FLOAT_EQ(burst.at<float>(0), 0.6f);
  EXPECT_FLOAT_EQ(burst.at<float>(2), 1.0f);
}

TEST(Vlad, L2Normalize) {
  cv::Mat v = rows({{3, 0, 4}});
  l2_normalize(v);
  EXPECT_FLOAT_EQ(v.at<float>(0), 0.6f);
  EXPECT_FLOAT_EQ(v.at<float>(2), 0.8f);
  cv::Mat zero = cv::Mat::zeros(1, 3, CV_32F);
  l2_normalize(zero);
  EXPECT_EQ(cv::countNonZero(zero), 0);
}

// The sgemm-based assignment against a plain loop over squared distances, across the 4096-row block
// boundary.
TEST(Vlad, AssignmentMatchesBruteForce) {
  std::mt19937 rng(7);
  std::normal_distribution<float> normal;
  cv::Mat x(5000, 16, CV_32F), c(9, 16, CV_32F);
  for (int i = 0; i < x.rows; ++i)
    for (int j = 0; j < x.cols; ++j) x.at<float>(i, j) = normal(rng);
  for (int i = 0; i < c.rows; ++i)
    for (int j = 0; j < c.cols; ++j) c.at<float>(i, j) = normal(rng);
  const auto nearest = assign_to_nearest(x, c);
  int mismatches = 0;
  for (int i = 0; i < x.rows; ++i) {
    int best = 0;
    double best_d = 1e300;
    for (int k = 0; k < c.rows; ++k) {
      double d = 0;
      for (int j = 0; j < x.cols; ++j) d += std::pow(x.at<float>(i, j) - c.at<float>(k, j), 2);
      if (d < best_d) best_d = d, best = k;
    }
    mismatches += nearest[i] != best;
  }
  EXPECT_EQ(mismatches, 0);
}

// The fused kernel against brute force in double (an independent oracle): every nearest word equal, for
// row counts that exercise the 3-row tiles and both tails, and a planted tie that must go to the lower word.
TEST(Vlad, FusedNearestWordKernelMatchesBruteForce) {
  if (!nearest_word_kernel_available()) GTEST_SKIP() << "no AVX-512 on this CPU; the sgemm path is used instead";
  cv::RNG rng(7);
  cv::Mat words(128, 128, CV_32F), rows(301, 128, CV_32F);
  rng.fill(words, cv::RNG::UNIFORM, 0.0, 1.0);
  rng.fill(rows, cv::RNG::UNIFORM, 0.0, 1.0);
  words.row(5).copyTo(words.row(90));  // words 5 and 90 are equal: a row nearest to them must get 5
  words.row(5).copyTo(rows.row(299));
  std::vector<float> words_t(128 * 128), half(128);
  for (int j = 0; j < 128; ++j) {
    half[j] = static_cast<float>(0.5 * words.row(j).dot(words.row(j)));
    for (int d = 0; d < 128; ++d) words_t[d * 128 + j] = words.at<float>(j, d);
  }
  for (const int n : {1, 2, 3, 4, 5, 300, 301}) {
    std::vector<int> nearest(n, -1);
    nearest_words_128(rows.ptr<float>(), n, words_t.data(), half.data(), nearest.data());
    for (int i = 0; i < n; ++i) {
      std::vector<double> distance(128, 0.0);
      int best = 0;
      for (int j = 0; j < 128; ++j) {
        for (int d = 0; d < 128; ++d) {
          const double e = static_cast<double>(rows.at<float>(i, d)) - words.at<float>(j, d);
          distance[j] += e * e;
        }
        if (distance[j] < distance[best]) best = j;
      }
      ASSERT_GE(nearest[i], 0);
      ASSERT_LT(nearest[i], 128);
      // Equal, or a float near-tie (distances about 21, float rounding about 1e-5 of that).
      if (nearest[i] != best) {
        EXPECT_LT(distance[nearest[i]] - distance[best], 1e-3) << "row " << i << " of " << n;
      }
      if (i == 299) {
        EXPECT_EQ(nearest[i], 5);
      }
    }
  }
  // The accumulator uses it for 128 x 128 words (and counts every row once).
  VladAccumulator fused(words);
  fused.add(rows);
  long total = 0;
  for (const long count : fused.counts()) total += count;
  EXPECT_EQ(total, 301);
  EXPECT_EQ(fused.counts()[90], 0);  // the duplicate of word 5 never wins a tie
}

}  // namespace
}  // namespace vprbench::densevlad
