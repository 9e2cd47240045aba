#pragma once
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vprbench::densevlad {

// PCA-whitening (Jegou & Chum, ECCV 2012): y_i = u_i . (x - mean) / sqrt(lambda_i) for the top principal
// directions u_i of the training vectors, lambda_i the variance along u_i.
struct PcaWhitening {
  cv::Mat mean;                    // 1 x D CV_32F
  cv::Mat components;              // P x D CV_32F, unit rows, by decreasing variance
  std::vector<float> eigenvalues;  // P variances (sample covariance, divided by N - 1), all > 0

  int input_dims() const { return mean.cols; }
  int output_dims() const { return components.rows; }
  bool empty() const { return components.empty(); }
  // The whitened projection of one 1 x D CV_32F row: 1 x P CV_32F, not normalised.
  cv::Mat apply(const cv::Mat& row) const;
};

struct PcaFitResult {
  PcaWhitening whitening;
  std::string note;  // set when fewer than the asked dims could be kept, and why
};

// Fits a whitening with at most `max_dims` outputs on the rows of `samples` (N x D CV_32F, N >= 2). Works
// on the N x N Gram matrix, so the cost is O(N^2 D + N^3) whatever D is: centred data have rank at most
// N - 1, so at most min(max_dims, N - 1) directions exist, and directions with (numerically) zero
// variance are dropped too. Component signs are fixed (largest-magnitude entry positive) so that the
// result does not depend on the eigen-solver's choice.
PcaFitResult fit_pca_whitening(const cv::Mat& samples, int max_dims);

// Regularises a whitening: every variance grows by `shrink` x the mean variance, so that directions of
// little variance are no longer blown up to unit variance. Needed when the whitening was fitted on few
// vectors: N vectors fully whitened in their N - 1 directions become equidistant from each other, so
// plain whitening of a small training set erases what told its images apart. 0 leaves it unchanged.
void shrink_whitening(PcaWhitening& whitening, double shrink);

}  // namespace vprbench::densevlad
