#pragma once
// Constant tensors while normalise_onnx folds a graph: the value type, its conversions from and to libonnx's
// TensorProto, and the index helpers the folds share (onnx_fold.cc). Includes libonnx's headers, so only the
// ONNX sources of CMakeLists.txt (VPRBENCH_ONNX_SOURCES, with their compile definitions) may include it.
#include <onnx/onnx_pb.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace vprbench::cnn {

// The most values a folded constant may have: larger ones are left to OpenCV.
inline constexpr std::int64_t kMaxFoldedValues = 16 << 20;

// A constant tensor during folding: integer types in `ints`, floating types in `reals`.
struct OnnxConst {
  int type = onnx::TensorProto_DataType_FLOAT;
  std::vector<std::int64_t> dims;
  std::vector<double> reals;
  std::vector<std::int64_t> ints;

  // nullopt for a tensor stored outside the model, larger than kMaxFoldedValues, of a type other than float,
  // double, int64, int32 and bool, or whose values do not match its dims.
  static std::optional<OnnxConst> from_tensor(const onnx::TensorProto& t);
  // The initializer `name` holding these values (as raw data).
  onnx::TensorProto to_tensor(const std::string& name) const;

  bool integral() const {
    return type == onnx::TensorProto_DataType_INT64 || type == onnx::TensorProto_DataType_INT32 ||
           type == onnx::TensorProto_DataType_BOOL;
  }
  std::int64_t count() const {
    std::int64_t n = 1;
    for (auto d : dims) n *= d;
    return n;
  }
  double real(std::int64_t i) const { return integral() ? static_cast<double>(ints[i]) : reals[i]; }
  std::int64_t integer(std::int64_t i) const { return integral() ? ints[i] : static_cast<std::int64_t>(reals[i]); }
  // Every value as an integer (shapes, axes, indices).
  std::vector<std::int64_t> integers() const;
  void resize(std::int64_t n) {
    if (integral())
      ints.assign(n, 0);
    else
      reals.assign(n, 0.0);
  }
  // Value i: `real_value` for a floating type, `int_value` for an integer one.
  void set(std::int64_t i, double real_value, std::int64_t int_value) {
    if (integral())
      ints[i] = int_value;
    else
      reals[i] = real_value;
  }
};

// Row-major strides of `dims`.
std::vector<std::int64_t> row_major_strides(const std::vector<std::int64_t>& dims);

// numpy broadcasting of several inputs: the output dims (nullopt when they do not broadcast), and, through
// broadcast_index, the flat index into input `c` of an output index.
std::optional<std::vector<std::int64_t>> broadcast_dims(const std::vector<const OnnxConst*>& in);
std::int64_t broadcast_index(const OnnxConst& c, const std::vector<std::int64_t>& out_index);

// Calls fn(flat, index) over every index of `dims`, in row-major order.
void for_each_index(const std::vector<std::int64_t>& dims,
                    const std::function<void(std::int64_t, const std::vector<std::int64_t>&)>& fn);

// An ONNX axis (negative: from the end) of a rank-`rank` tensor as an index from the front.
std::int64_t absolute_axis(std::int64_t axis, std::size_t rank);

// The node's attribute `name`: its integer value or `fallback`; the attribute itself or nullptr.
std::int64_t attribute_int(const onnx::NodeProto& node, const std::string& name, std::int64_t fallback);
const onnx::AttributeProto* find_attribute(const onnx::NodeProto& node, const std::string& name);

}  // namespace vprbench::cnn
