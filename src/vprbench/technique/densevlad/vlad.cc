#include "vprbench/technique/densevlad/vlad.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <cblas.h>

#include "vprbench/technique/densevlad/nearest_word_kernel.h"

namespace vprbench::densevlad {

namespace {

std::vector<float> vlad_centroid_norms(const cv::Mat& c) {
  std::vector<float> norms(c.rows);
  for (int j = 0; j < c.rows; ++j) norms[j] = static_cast<float>(c.row(j).dot(c.row(j)));
  return norms;
}

// Blocks bound the temporary to block x K floats whatever N is.
constexpr int kVladBlock = 4096;

// nearest[i] for n rows of x (n <= kVladBlock): one sgemm against the words, then the smallest
// |c|^2 - 2 x.c of each row (|x|^2 is the same for every word).
void vlad_assign_block(const float* x, int n, const cv::Mat& c, const std::vector<float>& norms, int* nearest) {
  const int k = c.rows, d = c.cols;
  thread_local std::vector<float> dots;
  dots.resize(static_cast<std::size_t>(n) * k);
  cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasTrans, n, k, d, 1.0f, x, d, c.ptr<float>(), d, 0.0f, dots.data(), k);
  for (int i = 0; i < n; ++i) {
    const float* row = dots.data() + static_cast<std::size_t>(i) * k;
    float best = std::numeric_limits<float>::infinity();
    int best_j = 0;
    for (int j = 0; j < k; ++j) {
      const float distance = norms[j] - 2.0f * row[j];
      if (distance < best) {
        best = distance;
        best_j = j;
      }
    }
    nearest[i] = best_j;
  }
}

}  // namespace

std::vector<int> assign_to_nearest(const cv::Mat& descriptors, const cv::Mat& centroids) {
  CV_Assert(descriptors.type() == CV_32F && centroids.type() == CV_32F);
  CV_Assert(descriptors.rows == 0 || descriptors.cols == centroids.cols);
  const int n = descriptors.rows;
  std::vector<int> nearest(n, 0);
  if (n == 0) return nearest;
  const cv::Mat x = descriptors.isContinuous() ? descriptors : descriptors.clone();
  const cv::Mat c = centroids.isContinuous() ? centroids : centroids.clone();
  const std::vector<float> norms = vlad_centroid_norms(c);
  for (int start = 0; start < n; start += kVladBlock)
    vlad_assign_block(x.ptr<float>(start), std::min(kVladBlock, n - start), c, norms, nearest.data() + start);
  return nearest;
}

VladAccumulator::VladAccumulator(const cv::Mat& centroids)
    : centroids_(centroids.isContinuous() ? centroids : centroids.clone()),
      centroid_norms_(vlad_centroid_norms(centroids_)),
      sums_(cv::Mat::zeros(centroids.rows, centroids.cols, CV_64F)),
      counts_(centroids.rows, 0) {
  const int k = centroids_.rows, d = centroids_.cols;
  fused_ = k == kNearestWordWords && d == kNearestWordDims && nearest_word_kernel_available();
  if (!fused_) return;
  words_t_.resize(static_cast<std::size_t>(k) * d);
  half_norms_.resize(k);
  for (int j = 0; j < k; ++j) {
    half_norms_[j] = 0.5f * centroid_norms_[j];
    for (int i = 0; i < d; ++i) words_t_[static_cast<std::size_t>(i) * k + j] = centroids_.at<float>(j, i);
  }
}

void VladAccumulator::add(const cv::Mat& descriptors) {
  if (descriptors.rows == 0) return;
  CV_Assert(descriptors.type() == CV_32F && descriptors.cols == centroids_.cols);
  const cv::Mat x = descriptors.isContinuous() ? descriptors : descriptors.clone();
  add(x.ptr<float>(), x.rows);
}

void VladAccumulator::add(const float* rows, int count) {
  const int d = centroids_.cols;
  thread_local std::vector<int> nearest;
  for (int start = 0; start < count; start += kVladBlock) {
    const int n = std::min(kVladBlock, count - start);
    const float* block = rows + static_cast<std::size_t>(start) * d;
    nearest.resize(n);
    if (fused_) {
      nearest_words_128(block, n, words_t_.data(), half_norms_.data(), nearest.data());
    } else {
      vlad_assign_block(block, n, centroids_, centroid_norms_, nearest.data());
    }
    add_assigned(block, n, nearest.data());
  }
}

void VladAccumulator::add_assigned(const float* rows, int count, const int* nearest) {
  const int d = centroids_.cols;
  for (int i = 0; i < count; ++i) {
    CV_DbgAssert(nearest[i] >= 0 && nearest[i] < centroids_.rows);
    const float* x = rows + static_cast<std::size_t>(i) * d;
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
