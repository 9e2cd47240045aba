// Constant folding of single ONNX nodes (onnx_fold.h): a table from op type to the function folding it. Kept out
// of the unity batches, like every file with libonnx's headers.
#include "vprbench/technique/cnn/onnx_fold.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>

namespace vprbench::cnn {

namespace {

using Inputs = std::vector<const OnnxConst*>;
using Index = std::vector<std::int64_t>;
// The value of `node` from its inputs `in` (nullptr: absent), of which the first, `x`, is there.
using Fold = std::optional<OnnxConst> (*)(const onnx::NodeProto& node, const OnnxConst& x, const Inputs& in);
// An elementwise value from two inputs' values, as reals and as integers: {real, integer}, of which
// OnnxConst::set keeps the one of the output's type.
using Values = std::pair<double, std::int64_t>;

// Whether there are `n` inputs, all there.
bool all_inputs(const Inputs& in, std::size_t n) {
  return in.size() == n && !std::count(in.begin(), in.end(), nullptr);
}

// An elementwise op with numpy broadcasting: an output of `type`, each of whose values `value(out, flat, index)`
// sets. nullopt: the shapes do not broadcast, or the output is too large.
template <typename Value>
std::optional<OnnxConst> fold_broadcast(const Inputs& in, int type, Value value) {
  const auto dims = broadcast_dims(in);
  if (!dims) return std::nullopt;
  OnnxConst out;
  out.type = type;
  out.dims = *dims;
  if (out.count() > kMaxFoldedValues) return std::nullopt;
  out.resize(out.count());
  for_each_index(out.dims, [&](std::int64_t flat, const Index& index) { value(out, flat, index); });
  return out;
}

// Two inputs with numpy broadcasting, the output of `type`: op(a, b, x, y) from the inputs' values as reals
// (a, b) and as integers (x, y).
template <typename Op>
std::optional<OnnxConst> fold_binary(const Inputs& in, int type, Op op) {
  if (!all_inputs(in, 2)) return std::nullopt;
  const OnnxConst &l = *in[0], &r = *in[1];
  return fold_broadcast(in, type, [&](OnnxConst& out, std::int64_t flat, const Index& index) {
    const std::int64_t il = broadcast_index(l, index), ir = broadcast_index(r, index);
    const auto [real, integer] = op(l.real(il), r.real(ir), l.integer(il), r.integer(ir));
    out.set(flat, real, integer);
  });
}

Values add(double a, double b, std::int64_t x, std::int64_t y) { return {a + b, x + y}; }
Values subtract(double a, double b, std::int64_t x, std::int64_t y) { return {a - b, x - y}; }
Values multiply(double a, double b, std::int64_t x, std::int64_t y) { return {a * b, x * y}; }
Values divide(double a, double b, std::int64_t x, std::int64_t y) { return {a / b, y != 0 ? x / y : 0}; }
Values power(double a, double b, std::int64_t, std::int64_t) {  // integer powers through double too
  return {std::pow(a, b), static_cast<std::int64_t>(std::pow(a, b))};
}

// Add, Sub, Mul, Div, Pow: the first input's type.
template <Values (*op)(double, double, std::int64_t, std::int64_t)>
std::optional<OnnxConst> fold_arithmetic(const onnx::NodeProto&, const OnnxConst& x, const Inputs& in) {
  return fold_binary(in, x.type, op);
}

// Equal: bool; integers compared as integers, floating values as doubles (by the first input's type).
std::optional<OnnxConst> fold_equal(const onnx::NodeProto&, const OnnxConst& x, const Inputs& in) {
  return fold_binary(in, onnx::TensorProto_DataType_BOOL,
                     [integral = x.integral()](double a, double b, std::int64_t l, std::int64_t r) {
                       return Values{0, integral ? l == r : a == b};
                     });
}

// Where(condition, a, b): the second input's type.
std::optional<OnnxConst> fold_where(const onnx::NodeProto&, const OnnxConst&, const Inputs& in) {
  if (!all_inputs(in, 3)) return std::nullopt;
  return fold_broadcast(in, in[1]->type, [&in](OnnxConst& out, std::int64_t flat, const Index& index) {
    const bool pick = in[0]->integer(broadcast_index(*in[0], index)) != 0;
    const OnnxConst& src = *in[pick ? 1 : 2];
    const std::int64_t k = broadcast_index(src, index);
    out.set(flat, src.real(k), src.integer(k));
  });
}

// Neg, Sqrt, Reciprocal: `op` on each value of a floating input.
template <double (*op)(double)>
std::optional<OnnxConst> fold_unary(const onnx::NodeProto&, const OnnxConst& x, const Inputs&) {
  if (x.integral()) return std::nullopt;
  OnnxConst out = x;
  for (auto& v : out.reals) v = op(v);
  return out;
}

double negate(double v) { return -v; }
double square_root(double v) { return std::sqrt(v); }
double reciprocal(double v) { return 1.0 / v; }

std::optional<OnnxConst> fold_cast(const onnx::NodeProto& node, const OnnxConst& x, const Inputs&) {
  OnnxConst out;
  out.type = static_cast<int>(attribute_int(node, "to", 0));
  out.dims = x.dims;
  out.resize(x.count());
  static const std::set<int> kKnown = {onnx::TensorProto_DataType_FLOAT, onnx::TensorProto_DataType_DOUBLE,
                                       onnx::TensorProto_DataType_INT64, onnx::TensorProto_DataType_INT32,
                                       onnx::TensorProto_DataType_BOOL};
  if (!kKnown.count(out.type)) return std::nullopt;
  for (std::int64_t i = 0; i < x.count(); ++i) {
    const double r = x.real(i);
    std::int64_t k = x.integer(i);
    if (out.type == onnx::TensorProto_DataType_BOOL) k = x.integral() ? k != 0 : r != 0;
    out.set(i, r, k);
  }
  return out;
}

// ConstantOfShape(shape x): the attribute `value` (one value) everywhere, float 0 without it.
std::optional<OnnxConst> fold_constant_of_shape(const onnx::NodeProto& node, const OnnxConst& x, const Inputs&) {
  OnnxConst out;
  out.dims = x.integers();
  out.type = onnx::TensorProto_DataType_FLOAT;
  double r = 0;
  std::int64_t k = 0;
  if (const auto* value = find_attribute(node, "value")) {
    const auto v = OnnxConst::from_tensor(value->t());
    if (!v || v->count() != 1) return std::nullopt;
    out.type = v->type;
    r = v->real(0);
    k = v->integer(0);
  }
  if (out.count() > kMaxFoldedValues) return std::nullopt;
  out.resize(out.count());
  for (std::int64_t i = 0; i < out.count(); ++i) out.set(i, r, k);
  return out;
}

// The axes of Unsqueeze and Squeeze: the second input (opset >= 13) or the attribute (before). nullopt: a
// second input that is not there as a constant.
std::optional<std::vector<std::int64_t>> squeeze_axes(const onnx::NodeProto& node, const Inputs& in) {
  std::vector<std::int64_t> axes;
  if (in.size() > 1 && in[1])
    axes = in[1]->integers();
  else if (const auto* a = find_attribute(node, "axes"))
    axes.assign(a->ints().begin(), a->ints().end());
  else if (in.size() > 1)
    return std::nullopt;  // a named axes input that is not constant
  return axes;
}

std::optional<OnnxConst> fold_unsqueeze(const onnx::NodeProto& node, const OnnxConst& x, const Inputs& in) {
  auto axes = squeeze_axes(node, in);
  if (!axes) return std::nullopt;
  OnnxConst out = x;
  const std::size_t rank = x.dims.size() + axes->size();
  for (auto& a : *axes) a = absolute_axis(a, rank);
  std::sort(axes->begin(), axes->end());
  for (auto a : *axes) {
    if (a < 0 || a > static_cast<std::int64_t>(out.dims.size())) return std::nullopt;
    out.dims.insert(out.dims.begin() + a, 1);
  }
  return out;
}

// Squeeze: the listed axes, or without any every axis of size 1.
std::optional<OnnxConst> fold_squeeze(const onnx::NodeProto& node, const OnnxConst& x, const Inputs& in) {
  const auto axes = squeeze_axes(node, in);
  if (!axes) return std::nullopt;
  OnnxConst out = x;
  std::vector<std::int64_t> dims;
  for (std::size_t k = 0; k < x.dims.size(); ++k) {
    const bool listed = std::any_of(axes->begin(), axes->end(), [&](std::int64_t a) {
      return absolute_axis(a, x.dims.size()) == static_cast<std::int64_t>(k);
    });
    if ((axes->empty() && x.dims[k] == 1) || listed) continue;
    dims.push_back(x.dims[k]);
  }
  out.dims = dims;
  return out;
}

// Reshape: 0 keeps the input's dim, -1 is inferred.
std::optional<OnnxConst> fold_reshape(const onnx::NodeProto&, const OnnxConst& x, const Inputs& in) {
  if (in.size() < 2 || !in[1]) return std::nullopt;
  auto shape = in[1]->integers();
  std::int64_t known = 1;
  int infer = -1;
  for (std::size_t k = 0; k < shape.size(); ++k) {
    if (shape[k] == 0 && k < x.dims.size()) shape[k] = x.dims[k];
    if (shape[k] == -1)
      infer = static_cast<int>(k);
    else
      known *= shape[k];
  }
  if (infer >= 0) {
    if (known == 0) return std::nullopt;
    shape[infer] = x.count() / known;
  }
  OnnxConst out = x;
  out.dims = shape;
  if (out.count() != x.count()) return std::nullopt;
  return out;
}

// Concat: inputs of one type and rank.
std::optional<OnnxConst> fold_concat(const onnx::NodeProto& node, const OnnxConst& x, const Inputs& in) {
  const std::int64_t axis = absolute_axis(attribute_int(node, "axis", 0), x.dims.size());
  OnnxConst out = x;
  std::int64_t total = 0;
  for (const auto* c : in) {
    if (!c || c->dims.size() != x.dims.size() || c->type != x.type) return std::nullopt;
    total += c->dims[axis];
  }
  out.dims[axis] = total;
  out.resize(out.count());
  const auto out_strides = row_major_strides(out.dims);
  std::int64_t base = 0;
  for (const auto* c : in) {
    for_each_index(c->dims, [&](std::int64_t flat, const Index& index) {
      std::int64_t o = 0;
      for (std::size_t k = 0; k < index.size(); ++k)
        o += (index[k] + (static_cast<std::int64_t>(k) == axis ? base : 0)) * out_strides[k];
      out.set(o, c->real(flat), c->integer(flat));
    });
    base += c->dims[axis];
  }
  return out;
}

// Gather(x, indices) along `axis`; negative indices count from the end.
std::optional<OnnxConst> fold_gather(const onnx::NodeProto& node, const OnnxConst& x, const Inputs& in) {
  if (in.size() != 2 || !in[1] || x.dims.empty()) return std::nullopt;
  const OnnxConst& idx = *in[1];
  const std::int64_t axis = absolute_axis(attribute_int(node, "axis", 0), x.dims.size());
  OnnxConst out;
  out.type = x.type;
  out.dims.assign(x.dims.begin(), x.dims.begin() + axis);
  out.dims.insert(out.dims.end(), idx.dims.begin(), idx.dims.end());
  out.dims.insert(out.dims.end(), x.dims.begin() + axis + 1, x.dims.end());
  out.resize(out.count());
  const auto x_strides = row_major_strides(x.dims);
  const std::size_t idx_rank = idx.dims.size();
  for_each_index(out.dims, [&](std::int64_t flat, const Index& index) {
    std::int64_t idx_flat = 0;
    for (std::size_t k = 0; k < idx_rank; ++k) idx_flat = idx_flat * idx.dims[k] + index[axis + k];
    std::int64_t pick = idx.integer(idx_flat);
    if (pick < 0) pick += x.dims[axis];
    std::int64_t src = pick * x_strides[axis];
    for (std::int64_t k = 0; k < axis; ++k) src += index[k] * x_strides[k];
    for (std::size_t k = axis + 1; k < x.dims.size(); ++k) src += index[k - 1 + idx_rank] * x_strides[k];
    out.set(flat, x.real(src), x.integer(src));
  });
  return out;
}

// Slice(x, starts, ends[, axes[, steps]]) (opset >= 10), with ONNX's clamping of starts and ends.
std::optional<OnnxConst> fold_slice(const onnx::NodeProto&, const OnnxConst& x, const Inputs& in) {
  if (in.size() < 3 || !in[1] || !in[2] || (in.size() > 3 && !in[3]) || (in.size() > 4 && !in[4])) return std::nullopt;
  const auto starts = in[1]->integers(), ends = in[2]->integers();
  std::vector<std::int64_t> axes, steps(starts.size(), 1);
  if (in.size() > 3) axes = in[3]->integers();
  if (in.size() > 4) steps = in[4]->integers();
  if (axes.empty())
    for (std::size_t k = 0; k < starts.size(); ++k) axes.push_back(static_cast<std::int64_t>(k));
  const std::size_t rank = x.dims.size();
  std::vector<std::int64_t> first(rank, 0), step(rank, 1), dims = x.dims;
  for (std::size_t k = 0; k < starts.size() && k < axes.size() && k < steps.size(); ++k) {
    const std::int64_t a = absolute_axis(axes[k], rank), d = x.dims[a], s = steps[k];
    if (s == 0) return std::nullopt;
    auto clampi = [](std::int64_t v, std::int64_t lo, std::int64_t hi) { return std::min(std::max(v, lo), hi); };
    std::int64_t b = starts[k] < 0 ? starts[k] + d : starts[k];
    std::int64_t e = ends[k] < 0 ? ends[k] + d : ends[k];
    b = s > 0 ? clampi(b, 0, d) : clampi(b, 0, d - 1);
    e = s > 0 ? clampi(e, 0, d) : clampi(e, -1, d - 1);
    first[a] = b;
    step[a] = s;
    dims[a] = s > 0 ? std::max<std::int64_t>(0, (e - b + s - 1) / s) : std::max<std::int64_t>(0, (b - e - s - 1) / -s);
  }
  OnnxConst out;
  out.type = x.type;
  out.dims = dims;
  out.resize(out.count());
  const auto x_strides = row_major_strides(x.dims);
  for_each_index(out.dims, [&](std::int64_t flat, const Index& index) {
    std::int64_t src = 0;
    for (std::size_t k = 0; k < rank; ++k) src += (first[k] + index[k] * step[k]) * x_strides[k];
    out.set(flat, x.real(src), x.integer(src));
  });
  return out;
}

const std::map<std::string, Fold>& folds() {
  static const std::map<std::string, Fold> table = {
      {"Add", fold_arithmetic<add>},
      {"Sub", fold_arithmetic<subtract>},
      {"Mul", fold_arithmetic<multiply>},
      {"Div", fold_arithmetic<divide>},
      {"Pow", fold_arithmetic<power>},
      {"Equal", fold_equal},
      {"Where", fold_where},
      {"Neg", fold_unary<negate>},
      {"Sqrt", fold_unary<square_root>},
      {"Reciprocal", fold_unary<reciprocal>},
      {"Cast", fold_cast},
      {"ConstantOfShape", fold_constant_of_shape},
      {"Unsqueeze", fold_unsqueeze},
      {"Squeeze", fold_squeeze},
      {"Reshape", fold_reshape},
      {"Concat", fold_concat},
      {"Gather", fold_gather},
      {"Slice", fold_slice},
  };
  return table;
}

}  // namespace

std::optional<OnnxConst> fold_onnx_node(const onnx::NodeProto& node, const Inputs& in) {
  // Every op folded here reads a first input (the elementwise ones check the others themselves).
  if (in.empty() || !in[0]) return std::nullopt;
  const auto& table = folds();
  const auto fold = table.find(node.op_type());
  if (fold == table.end()) return std::nullopt;
  return fold->second(node, *in[0], in);
}

}  // namespace vprbench::cnn
