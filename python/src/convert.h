#pragma once
// Conversions between numpy / Python values and the engine's types, each checking what it is given and saying
// what is wrong in one line (vprbench::Error, which Python sees as vprbench.Error).
#include <cstddef>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <opencv2/core.hpp>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/pipeline/array_evaluation.h"
#include "vprbench/technique/image_technique.h"

namespace vprbench::python {

namespace py = pybind11;

// A 2-d float16/float32/float64 array read in place (any strides, C or Fortran order, a memory map): only its
// pointer, shape and strides are kept, so a block of rows can be converted while the GIL is released (the
// caller keeps `array` alive).
struct FloatMatrixView {
  py::array array;
  const char* data = nullptr;
  std::size_t rows = 0, cols = 0;
  std::ptrdiff_t row_stride = 0, col_stride = 0;  // bytes
  int item_size = 4;                              // 2, 4 or 8
  std::string name;                               // for messages: "scores", "query"

  double at(std::size_t r, std::size_t c) const;
  // Rows first .. first+block.rows-1 into block (block.cols == cols).
  void copy_rows(std::size_t first, ScoreMatrix& block) const;
};

// Checks `object` is (or numpy turns it into, without a copy where it is an array) a 2-d float array of native
// byte order; throws vprbench::Error naming `name` otherwise.
FloatMatrixView float_matrix_view(py::handle object, const std::string& name);

// The whole matrix as row-major doubles (descriptors are copied: GEMM needs them packed).
pipeline::DescriptorRows descriptor_rows(const FloatMatrixView& view);

// A ground truth given as a GroundTruth, a (Q, R) boolean matrix, or a sequence of Q index lists (an index list of
// [-1] alone is a true negative, as in VPR-Bench's files). Every index must lie in 0..num_refs-1.
GroundTruth ground_truth_from(py::handle object, std::size_t num_queries, std::size_t num_refs);

// protocol: "standard" / "vprbench"; recall_at: None (the protocol's default) or a sequence of positive ints.
MetricsOptions metrics_options_from(const std::string& protocol, py::handle recall_at);

// The metrics as results.json's "metrics" object has them (its keys from results/metric_table.h, through the
// results.json writer itself), except that recall_at_n is a dict {N: value}; undefined values are None and their
// reasons are under "undefined".
py::dict metrics_to_dict(const Metrics& metrics);

// cv::Mat (1- or 3-channel, uint8 / float32 / float64) -> a numpy array that owns a copy.
py::array mat_to_array(const cv::Mat& mat);
// A numeric numpy array (1-d: one row; 2-d) -> a float32/float64 cv::Mat copy (other dtypes become float32).
cv::Mat array_to_mat(py::handle object, const std::string& name);
// An image as Python gives it: uint8 (H, W) or (H, W, 3); `order` "rgb" or "bgr". Returns 8-bit BGR.
cv::Mat image_from(py::handle object, const std::string& order);
// 8-bit BGR -> a (H, W, 3) uint8 RGB numpy array.
py::array rgb_array_of(const cv::Mat& bgr);

}  // namespace vprbench::python
