#include "vprbench/technique/densevlad/vlad.h"

#include <cmath>
#include <limits>

#include <cblas.h>

namespace vprbench::densevlad {

std::vector<int> assign_to_nearest(const cv::Mat& descriptors, const cv::Mat& centroids) {
  CV_Assert(descriptors.type() == CV_32F && centroids.type() == CV_32F);
  CV_Assert(descriptors.rows == 0 || descriptors.cols == centroids.cols);
  const int n = descriptors.rows, k = centroids.rows, d = centroids.cols;
  std::vector<int> nearest(n, 0);
  if (n == 0) return nearest;
  const cv::Mat x = descriptors.isContinuous() ? descriptors : descriptors.clone();
  const cv::Mat c = centroids.isContinuous() ? centroids : centroids.clone();
  std::vector<float> centroid_norms(k);
  for (int j = 0; j < k; ++j) centroid_norms[j] = static_cast<float>(c.row(j).dot(c.row(j)));

  // Blocks bound the temporary to block x K floats whatever N is.
  constexpr int kBlock = 4096;
  std::vector<float> dots(static_cast<std::size_t>(kBlock) * k);
  for (int start = 0; start < n; start += kBlock) {
    const int rows = std::min(kBlock, n - start);
    cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasTrans, rows, k, d, 1.0f, x.ptr<float>(start), d, c.ptr<float>(), d,
                0.0f, dots.data(), k);
    for (int i = 0; i < rows; ++i) {
      const float* row = dots.data() + static_cast<std::size_t>(i) * k;
      float best = std::numeric_limits<float>::infinity();
      int best_j = 0;
      for (int j = 0; j < k; ++j) {
        const float distance = centroid_norms[j] - 2.0f * row[j];  // |x|^2 is the same for every j
        if (distance < best) {
          best = distance;
          best_j = j;
        }
      }
      nearest[start + i] = best_j;
    }
  }
  return nearest;
}

VladAccumulator::VladAccumulator(const cv::Mat& centroids)
    : centroids_(centroids),
      sums_(cv::Mat::zeros(centroids.rows, centroids.cols, CV_64F)),
      counts_(centroids.rows, 0) {}

void VladAccumulator::add(const cv::Mat& descriptors) {
  if (descriptors.rows == 0) return;
  const std::vector<int> nearest = assign_to_nearest(descriptors, centroids_);
  const int d = centroids_.cols;
  for (int i = 0; i < descriptors.rows; ++i) {
    const float* x = descriptors.ptr<float>(i);
    double* sum = sums_.ptr<double>(nearest[i]);
    for (int j = 0; j < d; ++j) sum[j] += x[j];
    ++counts_[nearest[i]];
  }
}

cv::Mat VladAccumulator::raw() const {
  const int k = centroids_.rows, d = centroids_.cols;
  cv::Mat out(1, k * d, CV_32F);
  float* v = out.ptr<float>();
  for (int w = 0; w < k; ++w) {
    const double* sum = sums_.ptr<double>(w);
    const float* c = centroids_.ptr<float>(w);
    // sum over assigned x of (x - c) = (sum of x) - n c
    for (int j = 0; j < d; ++j) v[w * d + j] = static_cast<float>(sum[j] - static_cast<double>(counts_[w]) * c[j]);
  }
  return out;
}

void intra_normalize(cv::Mat& vlad, int words) {
  CV_Assert(vlad.type() == CV_32F && vlad.rows == 1 && words > 0 && vlad.cols % words == 0);
  const int d = vlad.cols / words;
  float* v = vlad.ptr<float>();
  for (int w = 0; w < words; ++w) {
    double squares = 0;
    for (int j = 0; j < d; ++j) squares += static_cast<double>(v[w * d + j]) * v[w * d + j];
    if (squares <= 0) continue;
    const double scale = 1.0 / std::sqrt(squares);
    for (int j = 0; j < d; ++j) v[w * d + j] = static_cast<float>(v[w * d + j] * scale);
  }
}

void l2_normalize(cv::Mat& row) {
  CV_Assert(row.type() == CV_32F && row.rows == 1);
  float* v = row.ptr<float>();
  double squares = 0;
  for (int j = 0; j < row.cols; ++j) squares += static_cast<double>(v[j]) * v[j];
  if (squares <= 0) return;
  const double scale = 1.0 / std::sqrt(squares);
  for (int j = 0; j < row.cols; ++j) v[j] = static_cast<float>(v[j] * scale);
}

cv::Mat normalized_vlad(const VladAccumulator& accumulator, int words) {
  cv::Mat v = accumulator.raw();
  intra_normalize(v, words);
  l2_normalize(v);
  return v;
}

}  // namespace vprbench::densevlad
