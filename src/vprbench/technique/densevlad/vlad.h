#pragma once
#include <vector>

#include <opencv2/core.hpp>

namespace vprbench::densevlad {

// Nearest centroid (squared Euclidean) of every row of `descriptors` (N x D, CV_32F); ties go to the
// lower index. The distances come from one BLAS sgemm per block: |x - c|^2 = |x|^2 - 2 x.c + |c|^2.
std::vector<int> assign_to_nearest(const cv::Mat& descriptors, const cv::Mat& centroids);

// VLAD (Jegou et al. 2010) with hard assignment: for each word k, the sum of the residuals x - c_k of the
// descriptors assigned to it. Descriptors may arrive in several batches (one per SIFT scale).
class VladAccumulator {
 public:
  // K x D CV_32F. add() assigns each descriptor to its nearest word with nearest_word_kernel.h's kernel for
  // 128 x 128 words on an AVX-512 CPU (DenseVLAD's case: no K x N distance matrix to write and scan), else
  // as assign_to_nearest does (sgemm + scan).
  explicit VladAccumulator(const cv::Mat& centroids);
  void add(const cv::Mat& descriptors);  // N x D CV_32F
  // `count` rows of D floats, row-major (a block straight from for_each_dense_sift_block, no copy).
  void add(const float* rows, int count);
  // `count` rows as add's, each already assigned to word nearest[i] (from assign_to_nearest, say).
  void add_assigned(const float* rows, int count, const int* nearest);
  // The raw K x D residual sums, as one 1 x (K*D) CV_32F row (word-major).
  cv::Mat raw() const;
  const std::vector<long>& counts() const { return counts_; }

 private:
  cv::Mat centroids_;                  // shares the caller's data (cv::Mat is reference-counted); continuous
  std::vector<float> centroid_norms_;  // |c_k|^2
  // 128 words of 128 dims on an AVX-512 CPU: the fused kernel of nearest_word_kernel.h, with its inputs.
  bool fused_ = false;
  std::vector<float> words_t_, half_norms_;
  cv::Mat sums_;  // K x D CV_64F, sum of the descriptors assigned to each word
  std::vector<long> counts_;
};

// Scales each of the `words` blocks of a 1 x (K*D) row to unit L2 norm (zero blocks stay zero):
// the intra-normalisation of Arandjelovic & Zisserman, "All about VLAD" (CVPR 2013).
void intra_normalize(cv::Mat& vlad, int words);
// Scales a row to unit L2 norm (a zero row stays zero).
void l2_normalize(cv::Mat& row);

// The full VLAD of a set of descriptor batches: residual sums, intra-normalised, then L2-normalised.
cv::Mat normalized_vlad(const VladAccumulator& accumulator, int words);

}  // namespace vprbench::densevlad
