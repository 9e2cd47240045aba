#pragma once
#include <cstdint>
#include <random>
#include <string>

#include <opencv2/core.hpp>

namespace vprbench::cnn {

// numpy's legacy global generator, bit for bit: np.random.seed(s) seeds MT19937 with init_genrand(s), and
// randn draws with the polar Box-Muller method, caching the second value of each pair (legacy_gauss).
// Reproducing it lets `alexnet` use the very projection matrix of the original code.
class NumpyLegacyRandom {
 public:
  explicit NumpyLegacyRandom(std::uint32_t seed) : mt_(seed) {}
  double uniform();  // random_sample(): 53-bit double in [0, 1)
  double gauss();    // one value of randn()

 private:
  std::mt19937 mt_;
  bool has_gauss_ = false;
  double gauss_ = 0;
};

// y = A x (+ b): a linear map applied to one row vector (PCA/whitening, random projection).
struct LinearMap {
  cv::Mat matrix;  // D_out x D_in float32
  cv::Mat bias;    // 1 x D_out float32, or empty
  bool empty() const { return matrix.empty(); }
  int input_dims() const { return matrix.cols; }
  cv::Mat apply(const cv::Mat& row) const;  // 1 x D_in -> 1 x D_out float32
};

// The matrix of np.random.seed(seed); randn(rows, cols * copies), with its `copies` column blocks summed:
// projecting `copies` stacked copies of x by the wide matrix equals projecting x once by the summed one.
// (The original AlexNet projected the 10 identical images of its Caffe batch: copies = 10 reproduces it.)
LinearMap gaussian_projection(int rows, int cols, std::uint32_t seed, int copies = 1);

// A PCA / whitening file: .npy float of shape (D_out, D_in) (y = A x) or (D_out, D_in + 1) (last column
// the bias: y = A x + b), and optionally a mean .npy (D_in) subtracted first (y = A (x - mean) [+ b]).
// `input_dims` is the size of the descriptor it applies to. Throws vprbench::Error naming the file.
LinearMap read_linear_map(const std::string& file, const std::string& mean_file, int input_dims);

}  // namespace vprbench::cnn
