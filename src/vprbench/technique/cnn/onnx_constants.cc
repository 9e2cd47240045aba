// Constant tensors for ONNX folding (onnx_constants.h). Kept out of the unity batches, like every file with
// libonnx's headers (its compile definitions, ONNX_NAMESPACE and ONNX_ML, come from CMakeLists.txt).
#include "vprbench/technique/cnn/onnx_constants.h"

#include <algorithm>
#include <cstring>

namespace vprbench::cnn {

namespace {

template <typename T>
void raw_values(const std::string& raw, std::vector<T>& out) {
  out.resize(raw.size() / sizeof(T));
  std::memcpy(out.data(), raw.data(), out.size() * sizeof(T));
}

}  // namespace

std::optional<OnnxConst> OnnxConst::from_tensor(const onnx::TensorProto& t) {
  OnnxConst c;
  c.type = t.data_type();
  c.dims.assign(t.dims().begin(), t.dims().end());
  if (t.data_location() == onnx::TensorProto_DataLocation_EXTERNAL) return std::nullopt;
  const std::int64_t n = c.count();
  if (n > kMaxFoldedValues) return std::nullopt;
  const bool raw = t.has_raw_data();
  switch (c.type) {
    case onnx::TensorProto_DataType_FLOAT: {
      std::vector<float> v;
      if (raw)
        raw_values(t.raw_data(), v);
      else
        v.assign(t.float_data().begin(), t.float_data().end());
      c.reals.assign(v.begin(), v.end());
      break;
    }
    case onnx::TensorProto_DataType_DOUBLE:
      if (raw)
        raw_values(t.raw_data(), c.reals);
      else
        c.reals.assign(t.double_data().begin(), t.double_data().end());
      break;
    case onnx::TensorProto_DataType_INT64:
      if (raw)
        raw_values(t.raw_data(), c.ints);
      else
        c.ints.assign(t.int64_data().begin(), t.int64_data().end());
      break;
    case onnx::TensorProto_DataType_INT32: {
      std::vector<std::int32_t> v;
      if (raw)
        raw_values(t.raw_data(), v);
      else
        v.assign(t.int32_data().begin(), t.int32_data().end());
      c.ints.assign(v.begin(), v.end());
      break;
    }
    case onnx::TensorProto_DataType_BOOL: {
      if (raw) {
        for (unsigned char b : t.raw_data()) c.ints.push_back(b != 0);
      } else {
        c.ints.assign(t.int32_data().begin(), t.int32_data().end());
      }
      break;
    }
    default:
      return std::nullopt;  // float16 and the rest are left to OpenCV
  }
  if (static_cast<std::int64_t>(c.integral() ? c.ints.size() : c.reals.size()) != n) return std::nullopt;
  return c;
}

onnx::TensorProto OnnxConst::to_tensor(const std::string& name) const {
  onnx::TensorProto t;
  t.set_name(name);
  t.set_data_type(type);
  for (auto d : dims) t.add_dims(d);
  std::string raw;
  auto put = [&raw](const auto& values) {
    raw.assign(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(values[0]));
  };
  switch (type) {
    case onnx::TensorProto_DataType_FLOAT: {
      std::vector<float> v(reals.begin(), reals.end());
      put(v);
      break;
    }
    case onnx::TensorProto_DataType_DOUBLE:
      put(reals);
      break;
    case onnx::TensorProto_DataType_INT64:
      put(ints);
      break;
    case onnx::TensorProto_DataType_INT32: {
      std::vector<std::int32_t> v(ints.begin(), ints.end());
      put(v);
      break;
    }
    default: {  // BOOL
      std::vector<std::uint8_t> v(ints.begin(), ints.end());
      put(v);
    }
  }
  t.set_raw_data(raw);
  return t;
}

std::vector<std::int64_t> OnnxConst::integers() const {
  std::vector<std::int64_t> v(count());
  for (std::int64_t i = 0; i < count(); ++i) v[i] = integer(i);
  return v;
}

std::vector<std::int64_t> row_major_strides(const std::vector<std::int64_t>& dims) {
  std::vector<std::int64_t> s(dims.size(), 1);
  for (int i = static_cast<int>(dims.size()) - 2; i >= 0; --i) s[i] = s[i + 1] * dims[i + 1];
  return s;
}

std::optional<std::vector<std::int64_t>> broadcast_dims(const std::vector<const OnnxConst*>& in) {
  std::size_t rank = 0;
  for (const auto* c : in) rank = std::max(rank, c->dims.size());
  std::vector<std::int64_t> out(rank, 1);
  for (const auto* c : in)
    for (std::size_t k = 0; k < c->dims.size(); ++k) {
      const std::int64_t d = c->dims[c->dims.size() - 1 - k];
      std::int64_t& o = out[rank - 1 - k];
      if (d == o || d == 1) continue;
      if (o != 1) return std::nullopt;
      o = d;
    }
  return out;
}

std::int64_t broadcast_index(const OnnxConst& c, const std::vector<std::int64_t>& out_index) {
  const std::size_t offset = out_index.size() - c.dims.size();
  std::int64_t flat = 0;
  for (std::size_t k = 0; k < c.dims.size(); ++k)
    flat = flat * c.dims[k] + (c.dims[k] == 1 ? 0 : out_index[offset + k]);
  return flat;
}

void for_each_index(const std::vector<std::int64_t>& dims,
                    const std::function<void(std::int64_t, const std::vector<std::int64_t>&)>& fn) {
  std::int64_t n = 1;
  for (auto d : dims) n *= d;
  std::vector<std::int64_t> index(dims.size(), 0);
  for (std::int64_t flat = 0; flat < n; ++flat) {
    fn(flat, index);
    for (int k = static_cast<int>(dims.size()) - 1; k >= 0; --k) {
      if (++index[k] < dims[k]) break;
      index[k] = 0;
    }
  }
}

std::int64_t absolute_axis(std::int64_t axis, std::size_t rank) {
  return axis < 0 ? axis + static_cast<std::int64_t>(rank) : axis;
}

std::int64_t attribute_int(const onnx::NodeProto& node, const std::string& name, std::int64_t fallback) {
  for (const auto& a : node.attribute())
    if (a.name() == name) return a.i();
  return fallback;
}

const onnx::AttributeProto* find_attribute(const onnx::NodeProto& node, const std::string& name) {
  for (const auto& a : node.attribute())
    if (a.name() == name) return &a;
  return nullptr;
}

}  // namespace vprbench::cnn
