#include "vprbench/technique/densevlad/pca_whitening.h"

#include <algorithm>
#include <cmath>

#include <cblas.h>

#include "vprbench/core/error.h"

namespace vprbench::densevlad {

cv::Mat PcaWhitening::apply(const cv::Mat& row) const {
  CV_Assert(row.type() == CV_32F && row.rows == 1 && row.cols == input_dims());
  cv::Mat centred = row - mean;
  cv::Mat out(1, output_dims(), CV_32F);
  cblas_sgemv(CblasRowMajor, CblasNoTrans, components.rows, components.cols, 1.0f, components.ptr<float>(),
              components.cols, centred.ptr<float>(), 1, 0.0f, out.ptr<float>(), 1);
  float* y = out.ptr<float>();
  for (int i = 0; i < output_dims(); ++i)
    y[i] = static_cast<float>(y[i] / std::sqrt(static_cast<double>(eigenvalues[i])));
  return out;
}

PcaFitResult fit_pca_whitening(const cv::Mat& samples, int max_dims) {
  CV_Assert(samples.type() == CV_32F);
  const int n = samples.rows, d = samples.cols;
  if (n < 2) throw Error("PCA-whitening needs at least 2 training vectors, got " + std::to_string(n));
  if (max_dims < 1) throw Error("PCA-whitening needs at least 1 output dimension, got " + std::to_string(max_dims));

  cv::Mat x;
  samples.convertTo(x, CV_64F);
  cv::Mat mean;
  cv::reduce(x, mean, 0, cv::REDUCE_AVG, CV_64F);
  for (int i = 0; i < n; ++i) x.row(i) -= mean;

  // Gram matrix G = X X^T: its eigenvectors v give the principal directions X^T v / sqrt(mu).
  cv::Mat gram(n, n, CV_64F);
  cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, n, n, d, 1.0, x.ptr<double>(), d, x.ptr<double>(), d, 0.0,
              gram.ptr<double>(), n);
  cv::Mat mu, v;  // mu descending, v's rows the eigenvectors
  if (!cv::eigen(gram, mu, v)) throw Error("PCA-whitening: the eigen-decomposition did not converge");

  const double top = mu.at<double>(0);
  const int possible = std::min(n - 1, d);
  int kept = 0;
  while (kept < std::min(max_dims, possible) && top > 0 && mu.at<double>(kept) > 1e-9 * top) ++kept;
  if (kept == 0) throw Error("PCA-whitening: the training vectors are all identical");

  PcaFitResult result;
  if (kept < max_dims) {
    result.note =
        "kept " + std::to_string(kept) + " of the " + std::to_string(max_dims) + " PCA dims asked for: " +
        (kept == n - 1 && kept < d ? std::to_string(n) + " training vectors span at most " + std::to_string(n - 1)
                                   : std::string("the other directions have no variance in the training set"));
  }

  // U = diag(1 / sqrt(mu)) V_kept X: unit rows.
  cv::Mat u(kept, d, CV_64F);
  cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, kept, d, n, 1.0, v.ptr<double>(), n, x.ptr<double>(), d, 0.0,
              u.ptr<double>(), d);
  result.whitening.eigenvalues.resize(kept);
  for (int i = 0; i < kept; ++i) {
    const double m = mu.at<double>(i);
    double* row = u.ptr<double>(i);
    // Renormalise explicitly: 1/sqrt(mu) is exact only in exact arithmetic.
    double squares = 0;
    for (int j = 0; j < d; ++j) squares += row[j] * row[j];
    const double scale = 1.0 / std::sqrt(squares);
    int largest = 0;
    for (int j = 0; j < d; ++j)
      if (std::abs(row[j]) > std::abs(row[largest])) largest = j;
    const double sign = row[largest] < 0 ? -1.0 : 1.0;
    for (int j = 0; j < d; ++j) row[j] *= sign * scale;
    result.whitening.eigenvalues[i] = static_cast<float>(m / (n - 1));
  }
  u.convertTo(result.whitening.components, CV_32F);
  mean.convertTo(result.whitening.mean, CV_32F);
  return result;
}

void shrink_whitening(PcaWhitening& whitening, double shrink) {
  if (whitening.empty() || shrink == 0) return;
  double mean = 0;
  for (const float e : whitening.eigenvalues) mean += e;
  mean /= static_cast<double>(whitening.eigenvalues.size());
  for (float& e : whitening.eigenvalues) e = static_cast<float>(e + shrink * mean);
}

}  // namespace vprbench::densevlad
