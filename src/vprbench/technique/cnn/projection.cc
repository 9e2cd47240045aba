#include "vprbench/technique/cnn/projection.h"

#include <cblas.h>

#include <cmath>

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"

namespace vprbench::cnn {

double NumpyLegacyRandom::uniform() {
  const std::uint32_t a = mt_() >> 5, b = mt_() >> 6;
  return (a * 67108864.0 + b) / 9007199254740992.0;
}

double NumpyLegacyRandom::gauss() {
  if (has_gauss_) {
    has_gauss_ = false;
    return gauss_;
  }
  double x1 = 0, x2 = 0, r2 = 0;
  do {
    x1 = 2.0 * uniform() - 1.0;
    x2 = 2.0 * uniform() - 1.0;
    r2 = x1 * x1 + x2 * x2;
  } while (r2 >= 1.0 || r2 == 0.0);
  const double f = std::sqrt(-2.0 * std::log(r2) / r2);
  gauss_ = f * x1;
  has_gauss_ = true;
  return f * x2;
}

cv::Mat LinearMap::apply(const cv::Mat& row) const {
  CV_Assert(row.type() == CV_32F && static_cast<int>(row.total()) == matrix.cols && matrix.isContinuous());
  cv::Mat in = row.isContinuous() ? row : row.clone();
  cv::Mat out = bias.empty() ? cv::Mat::zeros(1, matrix.rows, CV_32F) : bias.clone();
  cblas_sgemv(CblasRowMajor, CblasNoTrans, matrix.rows, matrix.cols, 1.0f, matrix.ptr<float>(), matrix.cols,
              in.ptr<float>(), 1, 1.0f, out.ptr<float>(), 1);
  return out;
}

LinearMap gaussian_projection(int rows, int cols, std::uint32_t seed, int copies) {
  NumpyLegacyRandom rng(seed);
  LinearMap map;
  map.matrix = cv::Mat::zeros(rows, cols, CV_32F);
  // Summed in float64 per element, then stored as float32 (the original multiplies in float64).
  std::vector<double> row(cols);
  for (int r = 0; r < rows; ++r) {
    std::fill(row.begin(), row.end(), 0.0);
    for (int k = 0; k < copies; ++k)
      for (int c = 0; c < cols; ++c) row[c] += rng.gauss();
    float* out = map.matrix.ptr<float>(r);
    for (int c = 0; c < cols; ++c) out[c] = static_cast<float>(row[c]);
  }
  return map;
}

LinearMap read_linear_map(const std::string& file, const std::string& mean_file, int input_dims) {
  const NpyArray array = read_npy(file, false);
  if (!array.is_numeric() || array.shape.size() != 2 || array.shape[0] == 0 || array.shape[1] == 0)
    throw Error(file + ": a PCA/projection file must be a 2-d numeric array (D_out, D_in) or (D_out, D_in + 1)");
  const auto values = array.to_floats();
  const int rows = static_cast<int>(array.shape[0]), cols = static_cast<int>(array.shape[1]);
  const cv::Mat all(rows, cols, CV_32F, const_cast<float*>(values.data()));
  LinearMap map;
  if (cols == input_dims) {
    map.matrix = all.clone();
  } else if (cols == input_dims + 1) {
    map.matrix = all.colRange(0, input_dims).clone();
    map.bias = all.col(input_dims).t();
  } else {
    throw Error(file + ": PCA/projection has shape (" + std::to_string(rows) + ", " + std::to_string(cols) +
                "), the descriptor before it has " + std::to_string(input_dims) + " values");
  }
  if (!mean_file.empty()) {
    const NpyArray mean = read_npy(mean_file, false);
    if (!mean.is_numeric() || static_cast<int>(mean.size()) != input_dims)
      throw Error(mean_file + ": PCA mean must hold " + std::to_string(input_dims) + " numbers");
    const auto m = mean.to_floats();
    // A (x - mu) + b = A x + (b - A mu).
    const cv::Mat mu(1, input_dims, CV_32F, const_cast<float*>(m.data()));
    cv::Mat shift = -(map.matrix * mu.t()).t();
    map.bias = map.bias.empty() ? cv::Mat(shift) : cv::Mat(map.bias + shift);
  }
  return map;
}

}  // namespace vprbench::cnn
