// ONNX graph normalisation before OpenCV reads a model: libonnx's protobuf classes and shape inference. Kept out
// of the unity batches (its own compile definitions, ONNX_NAMESPACE and ONNX_ML, come from CMakeLists.txt).
#include "vprbench/technique/cnn/onnx_normalise.h"

#include <onnx/onnx_pb.h>
#include <onnx/shape_inference/implementation.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "vprbench/core/error.h"

namespace vprbench::cnn {

namespace {

constexpr std::int64_t kMaxFoldedValues = 16 << 20;

// A constant tensor during folding: integer types in `ints`, floating types in `reals`.
struct OnnxConst {
  int type = onnx::TensorProto_DataType_FLOAT;
  std::vector<std::int64_t> dims;
  std::vector<double> reals;
  std::vector<std::int64_t> ints;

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
  void resize(std::int64_t n) {
    if (integral())
      ints.assign(n, 0);
    else
      reals.assign(n, 0.0);
  }
  void set(std::int64_t i, double real_value, std::int64_t int_value) {
    if (integral())
      ints[i] = int_value;
    else
      reals[i] = real_value;
  }
};

template <typename T>
void onnx_raw_values(const std::string& raw, std::vector<T>& out) {
  out.resize(raw.size() / sizeof(T));
  std::memcpy(out.data(), raw.data(), out.size() * sizeof(T));
}

std::optional<OnnxConst> onnx_const_from(const onnx::TensorProto& t) {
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
        onnx_raw_values(t.raw_data(), v);
      else
        v.assign(t.float_data().begin(), t.float_data().end());
      c.reals.assign(v.begin(), v.end());
      break;
    }
    case onnx::TensorProto_DataType_DOUBLE:
      if (raw)
        onnx_raw_values(t.raw_data(), c.reals);
      else
        c.reals.assign(t.double_data().begin(), t.double_data().end());
      break;
    case onnx::TensorProto_DataType_INT64:
      if (raw)
        onnx_raw_values(t.raw_data(), c.ints);
      else
        c.ints.assign(t.int64_data().begin(), t.int64_data().end());
      break;
    case onnx::TensorProto_DataType_INT32: {
      std::vector<std::int32_t> v;
      if (raw)
        onnx_raw_values(t.raw_data(), v);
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

onnx::TensorProto onnx_tensor_from(const OnnxConst& c, const std::string& name) {
  onnx::TensorProto t;
  t.set_name(name);
  t.set_data_type(c.type);
  for (auto d : c.dims) t.add_dims(d);
  std::string raw;
  auto put = [&raw](const auto& values) {
    raw.assign(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(values[0]));
  };
  switch (c.type) {
    case onnx::TensorProto_DataType_FLOAT: {
      std::vector<float> v(c.reals.begin(), c.reals.end());
      put(v);
      break;
    }
    case onnx::TensorProto_DataType_DOUBLE:
      put(c.reals);
      break;
    case onnx::TensorProto_DataType_INT64:
      put(c.ints);
      break;
    case onnx::TensorProto_DataType_INT32: {
      std::vector<std::int32_t> v(c.ints.begin(), c.ints.end());
      put(v);
      break;
    }
    default: {  // BOOL
      std::vector<std::uint8_t> v(c.ints.begin(), c.ints.end());
      put(v);
    }
  }
  t.set_raw_data(raw);
  return t;
}

// Row-major strides of `dims`.
std::vector<std::int64_t> onnx_strides(const std::vector<std::int64_t>& dims) {
  std::vector<std::int64_t> s(dims.size(), 1);
  for (int i = static_cast<int>(dims.size()) - 2; i >= 0; --i) s[i] = s[i + 1] * dims[i + 1];
  return s;
}

// numpy broadcasting of several inputs: the output dims and, per input, the flat index for each output index.
std::optional<std::vector<std::int64_t>> onnx_broadcast_dims(const std::vector<const OnnxConst*>& in) {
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

std::int64_t onnx_broadcast_index(const OnnxConst& c, const std::vector<std::int64_t>& out_index) {
  const std::size_t offset = out_index.size() - c.dims.size();
  std::int64_t flat = 0;
  for (std::size_t k = 0; k < c.dims.size(); ++k)
    flat = flat * c.dims[k] + (c.dims[k] == 1 ? 0 : out_index[offset + k]);
  return flat;
}

// Calls fn(flat, index) over every index of `dims`.
void onnx_for_each_index(const std::vector<std::int64_t>& dims,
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

std::int64_t onnx_attr_int(const onnx::NodeProto& node, const std::string& name, std::int64_t fallback) {
  for (const auto& a : node.attribute())
    if (a.name() == name) return a.i();
  return fallback;
}

const onnx::AttributeProto* onnx_attr(const onnx::NodeProto& node, const std::string& name) {
  for (const auto& a : node.attribute())
    if (a.name() == name) return &a;
  return nullptr;
}

std::vector<std::int64_t> onnx_const_ints(const OnnxConst& c) {
  std::vector<std::int64_t> v(c.count());
  for (std::int64_t i = 0; i < c.count(); ++i) v[i] = c.integer(i);
  return v;
}

std::int64_t onnx_axis(std::int64_t axis, std::size_t rank) {
  return axis < 0 ? axis + static_cast<std::int64_t>(rank) : axis;
}

// Evaluates one node of a simple op on constant inputs (empty names are absent optional inputs). nullopt: not
// folded (another op, a case not handled, too large).
std::optional<OnnxConst> onnx_fold(const onnx::NodeProto& node, const std::vector<const OnnxConst*>& in) {
  const std::string& op = node.op_type();
  static const std::set<std::string> kBinary = {"Add", "Sub", "Mul", "Div", "Pow", "Equal"};
  static const std::set<std::string> kUnary = {"Neg", "Sqrt", "Reciprocal"};
  if (kBinary.count(op) || op == "Where") {
    const std::size_t arity = op == "Where" ? 3 : 2;
    if (in.size() != arity || std::count(in.begin(), in.end(), nullptr)) return std::nullopt;
    const auto dims = onnx_broadcast_dims(in);
    if (!dims) return std::nullopt;
    OnnxConst out;
    out.type = op == "Equal" ? onnx::TensorProto_DataType_BOOL : (op == "Where" ? in[1]->type : in[0]->type);
    out.dims = *dims;
    if (out.count() > kMaxFoldedValues) return std::nullopt;
    out.resize(out.count());
    onnx_for_each_index(out.dims, [&](std::int64_t flat, const std::vector<std::int64_t>& index) {
      if (op == "Where") {
        const bool pick = in[0]->integer(onnx_broadcast_index(*in[0], index)) != 0;
        const OnnxConst& src = *in[pick ? 1 : 2];
        const std::int64_t k = onnx_broadcast_index(src, index);
        out.set(flat, src.real(k), src.integer(k));
        return;
      }
      const std::int64_t ia = onnx_broadcast_index(*in[0], index), ib = onnx_broadcast_index(*in[1], index);
      const double a = in[0]->real(ia), b = in[1]->real(ib);
      const std::int64_t x = in[0]->integer(ia), y = in[1]->integer(ib);
      if (op == "Add") out.set(flat, a + b, x + y);
      if (op == "Sub") out.set(flat, a - b, x - y);
      if (op == "Mul") out.set(flat, a * b, x * y);
      if (op == "Div") out.set(flat, a / b, y != 0 ? x / y : 0);
      if (op == "Pow") out.set(flat, std::pow(a, b), static_cast<std::int64_t>(std::pow(a, b)));
      if (op == "Equal") out.set(flat, 0, in[0]->integral() ? x == y : a == b);
    });
    return out;
  }
  if (in.empty() || !in[0]) return std::nullopt;
  const OnnxConst& x = *in[0];
  if (kUnary.count(op)) {
    if (x.integral()) return std::nullopt;
    OnnxConst out = x;
    for (auto& v : out.reals) v = op == "Neg" ? -v : (op == "Sqrt" ? std::sqrt(v) : 1.0 / v);
    return out;
  }
  if (op == "Cast") {
    OnnxConst out;
    out.type = static_cast<int>(onnx_attr_int(node, "to", 0));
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
  if (op == "ConstantOfShape") {
    OnnxConst out;
    out.dims = onnx_const_ints(x);
    out.type = onnx::TensorProto_DataType_FLOAT;
    double r = 0;
    std::int64_t k = 0;
    if (const auto* value = onnx_attr(node, "value")) {
      const auto v = onnx_const_from(value->t());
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
  if (op == "Unsqueeze" || op == "Squeeze") {
    std::vector<std::int64_t> axes;
    if (in.size() > 1 && in[1])
      axes = onnx_const_ints(*in[1]);
    else if (const auto* a = onnx_attr(node, "axes"))
      axes.assign(a->ints().begin(), a->ints().end());
    else if (in.size() > 1)
      return std::nullopt;  // a named axes input that is not constant
    OnnxConst out = x;
    if (op == "Unsqueeze") {
      const std::size_t rank = x.dims.size() + axes.size();
      for (auto& a : axes) a = onnx_axis(a, rank);
      std::sort(axes.begin(), axes.end());
      for (auto a : axes) {
        if (a < 0 || a > static_cast<std::int64_t>(out.dims.size())) return std::nullopt;
        out.dims.insert(out.dims.begin() + a, 1);
      }
    } else {
      std::vector<std::int64_t> dims;
      for (std::size_t k = 0; k < x.dims.size(); ++k) {
        const bool listed = std::any_of(axes.begin(), axes.end(), [&](std::int64_t a) {
          return onnx_axis(a, x.dims.size()) == static_cast<std::int64_t>(k);
        });
        if ((axes.empty() && x.dims[k] == 1) || listed) continue;
        dims.push_back(x.dims[k]);
      }
      out.dims = dims;
    }
    return out;
  }
  if (op == "Reshape") {
    if (in.size() < 2 || !in[1]) return std::nullopt;
    auto shape = onnx_const_ints(*in[1]);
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
  if (op == "Concat") {
    const std::int64_t axis = onnx_axis(onnx_attr_int(node, "axis", 0), x.dims.size());
    OnnxConst out = x;
    std::int64_t total = 0;
    for (const auto* c : in) {
      if (!c || c->dims.size() != x.dims.size() || c->type != x.type) return std::nullopt;
      total += c->dims[axis];
    }
    out.dims[axis] = total;
    out.resize(out.count());
    const auto out_strides = onnx_strides(out.dims);
    std::int64_t base = 0;
    for (const auto* c : in) {
      onnx_for_each_index(c->dims, [&](std::int64_t flat, const std::vector<std::int64_t>& index) {
        std::int64_t o = 0;
        for (std::size_t k = 0; k < index.size(); ++k)
          o += (index[k] + (static_cast<std::int64_t>(k) == axis ? base : 0)) * out_strides[k];
        out.set(o, c->real(flat), c->integer(flat));
      });
      base += c->dims[axis];
    }
    return out;
  }
  if (op == "Gather") {
    if (in.size() != 2 || !in[1] || x.dims.empty()) return std::nullopt;
    const OnnxConst& idx = *in[1];
    const std::int64_t axis = onnx_axis(onnx_attr_int(node, "axis", 0), x.dims.size());
    OnnxConst out;
    out.type = x.type;
    out.dims.assign(x.dims.begin(), x.dims.begin() + axis);
    out.dims.insert(out.dims.end(), idx.dims.begin(), idx.dims.end());
    out.dims.insert(out.dims.end(), x.dims.begin() + axis + 1, x.dims.end());
    out.resize(out.count());
    const auto x_strides = onnx_strides(x.dims);
    const std::size_t idx_rank = idx.dims.size();
    onnx_for_each_index(out.dims, [&](std::int64_t flat, const std::vector<std::int64_t>& index) {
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
  if (op == "Slice") {
    if (in.size() < 3 || !in[1] || !in[2] || (in.size() > 3 && !in[3]) || (in.size() > 4 && !in[4]))
      return std::nullopt;
    const auto starts = onnx_const_ints(*in[1]), ends = onnx_const_ints(*in[2]);
    std::vector<std::int64_t> axes, steps(starts.size(), 1);
    if (in.size() > 3) axes = onnx_const_ints(*in[3]);
    if (in.size() > 4) steps = onnx_const_ints(*in[4]);
    if (axes.empty())
      for (std::size_t k = 0; k < starts.size(); ++k) axes.push_back(static_cast<std::int64_t>(k));
    const std::size_t rank = x.dims.size();
    std::vector<std::int64_t> first(rank, 0), step(rank, 1), dims = x.dims;
    for (std::size_t k = 0; k < starts.size() && k < axes.size() && k < steps.size(); ++k) {
      const std::int64_t a = onnx_axis(axes[k], rank), d = x.dims[a], s = steps[k];
      if (s == 0) return std::nullopt;
      auto clampi = [](std::int64_t v, std::int64_t lo, std::int64_t hi) { return std::min(std::max(v, lo), hi); };
      std::int64_t b = starts[k] < 0 ? starts[k] + d : starts[k];
      std::int64_t e = ends[k] < 0 ? ends[k] + d : ends[k];
      b = s > 0 ? clampi(b, 0, d) : clampi(b, 0, d - 1);
      e = s > 0 ? clampi(e, 0, d) : clampi(e, -1, d - 1);
      first[a] = b;
      step[a] = s;
      dims[a] =
          s > 0 ? std::max<std::int64_t>(0, (e - b + s - 1) / s) : std::max<std::int64_t>(0, (b - e - s - 1) / -s);
    }
    OnnxConst out;
    out.type = x.type;
    out.dims = dims;
    out.resize(out.count());
    const auto x_strides = onnx_strides(x.dims);
    onnx_for_each_index(out.dims, [&](std::int64_t flat, const std::vector<std::int64_t>& index) {
      std::int64_t src = 0;
      for (std::size_t k = 0; k < rank; ++k) src += (first[k] + index[k] * step[k]) * x_strides[k];
      out.set(flat, x.real(src), x.integer(src));
    });
    return out;
  }
  return std::nullopt;
}

// The value of a Constant node.
std::optional<OnnxConst> onnx_constant_node(const onnx::NodeProto& node) {
  for (const auto& a : node.attribute()) {
    if (a.name() == "value") return onnx_const_from(a.t());
    OnnxConst c;
    if (a.name() == "value_float") {
      c.reals = {a.f()};
    } else if (a.name() == "value_floats") {
      c.reals.assign(a.floats().begin(), a.floats().end());
      c.dims = {static_cast<std::int64_t>(c.reals.size())};
    } else if (a.name() == "value_int") {
      c.type = onnx::TensorProto_DataType_INT64;
      c.ints = {a.i()};
    } else if (a.name() == "value_ints") {
      c.type = onnx::TensorProto_DataType_INT64;
      c.ints.assign(a.ints().begin(), a.ints().end());
      c.dims = {static_cast<std::int64_t>(c.ints.size())};
    } else {
      continue;
    }
    return c;
  }
  return std::nullopt;
}

// Removes Identity nodes; returns how many.
int onnx_remove_identities(onnx::GraphProto& graph) {
  std::set<std::string> graph_outputs;
  for (const auto& o : graph.output()) graph_outputs.insert(o.name());
  std::map<std::string, std::string> rename;  // value -> value it stands for
  auto resolve = [&rename](std::string name) {
    for (auto it = rename.find(name); it != rename.end(); it = rename.find(name)) name = it->second;
    return name;
  };
  std::map<std::string, int> producer;  // value -> index of the node writing it
  for (int i = 0; i < graph.node_size(); ++i)
    for (const auto& o : graph.node(i).output()) producer[o] = i;
  std::vector<bool> drop(graph.node_size(), false);
  std::map<std::string, std::string> rename_output;  // producer output -> graph output name
  int removed = 0;
  for (int i = 0; i < graph.node_size(); ++i) {
    const auto& node = graph.node(i);
    if (node.op_type() != "Identity" || node.input_size() != 1 || node.output_size() != 1) continue;
    const std::string in = resolve(node.input(0)), out = node.output(0);
    if (graph_outputs.count(out)) {
      // The value behind it must be a node output that is not itself a graph output: then that node writes the
      // graph output's name directly.
      const auto p = producer.find(in);
      if (p == producer.end() || graph_outputs.count(in) || rename_output.count(in)) continue;
      rename_output[in] = out;
    } else {
      rename[out] = in;
    }
    drop[i] = true;
    ++removed;
  }
  // Consumers of a renamed producer output read the graph output's name.
  for (const auto& [from, to] : rename_output) rename[from] = to;
  google::protobuf::RepeatedPtrField<onnx::NodeProto> kept;
  for (int i = 0; i < graph.node_size(); ++i) {
    if (drop[i]) continue;
    onnx::NodeProto* node = kept.Add();
    node->Swap(graph.mutable_node(i));
    for (auto& in : *node->mutable_input())
      if (!in.empty()) in = resolve(in);
    for (auto& out : *node->mutable_output()) {
      const auto it = rename_output.find(out);
      if (it != rename_output.end()) out = it->second;
    }
  }
  graph.mutable_node()->Swap(&kept);
  return removed;
}

}  // namespace

std::string OnnxNormalisation::summary() const {
  std::string text;
  auto add = [&text](const std::string& part) {
    if (!text.empty()) text += "; ";
    text += part;
  };
  if (identities_removed) add("removed " + std::to_string(identities_removed) + " Identity");
  if (clips_rewritten) add(std::to_string(clips_rewritten) + " Clip min/max inputs -> attributes");
  if (constants_folded) {
    std::string ops;
    for (const auto& op : folded_ops) ops += (ops.empty() ? "" : ", ") + op;
    add("folded " + std::to_string(constants_folded) + " constant nodes (" + ops + ")");
  }
  return text.empty() ? "unchanged" : text;
}

OnnxNormalisation normalise_onnx(std::span<const std::uint8_t> bytes, const std::string& name) {
  onnx::ModelProto model;
  if (bytes.size() > static_cast<std::size_t>(INT32_MAX) ||
      !model.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())) || !model.has_graph())
    throw Error(name + ": not an ONNX model (no ModelProto with a graph could be read)");
  OnnxNormalisation result;
  onnx::GraphProto& graph = *model.mutable_graph();
  result.identities_removed = onnx_remove_identities(graph);

  // Static shapes from ONNX shape inference, for Shape nodes. A model it cannot infer keeps its Shape nodes.
  std::map<std::string, std::vector<std::int64_t>> shapes;
  const int value_info_before = graph.value_info_size();
  try {
    onnx::shape_inference::InferShapes(model);
  } catch (const std::exception&) {
  }
  auto note_shape = [&shapes](const onnx::ValueInfoProto& v) {
    if (!v.type().has_tensor_type() || !v.type().tensor_type().has_shape()) return;
    std::vector<std::int64_t> dims;
    for (const auto& d : v.type().tensor_type().shape().dim()) {
      if (!d.has_dim_value()) return;
      dims.push_back(d.dim_value());
    }
    shapes[v.name()] = dims;
  };
  for (const auto& v : graph.value_info()) note_shape(v);
  for (const auto& v : graph.input()) note_shape(v);
  for (const auto& v : graph.output()) note_shape(v);
  // What shape inference added is dropped again: the model keeps its own value_info.
  while (graph.value_info_size() > value_info_before) graph.mutable_value_info()->RemoveLast();

  // Constants by value name: initializers are read on first use.
  std::map<std::string, const onnx::TensorProto*> initializers;
  for (const auto& t : graph.initializer()) initializers[t.name()] = &t;
  std::map<std::string, std::optional<OnnxConst>> constants;
  auto constant = [&](const std::string& value) -> const OnnxConst* {
    auto it = constants.find(value);
    if (it == constants.end()) {
      const auto init = initializers.find(value);
      if (init == initializers.end()) return nullptr;
      it = constants.emplace(value, onnx_const_from(*init->second)).first;
    }
    return it->second ? &*it->second : nullptr;
  };
  for (const auto& t : graph.initializer()) shapes[t.name()].assign(t.dims().begin(), t.dims().end());

  std::set<std::string> graph_outputs;
  for (const auto& o : graph.output()) graph_outputs.insert(o.name());
  std::vector<std::string> folded_values;
  google::protobuf::RepeatedPtrField<onnx::NodeProto> kept;
  for (auto& node : *graph.mutable_node()) {
    std::optional<OnnxConst> value;
    const bool single_output = node.output_size() == 1 && !graph_outputs.count(node.output(0));
    if (single_output && node.domain().empty()) {
      if (node.op_type() == "Constant") {
        value = onnx_constant_node(node);
      } else if (node.op_type() == "Shape" && node.input_size() == 1 && shapes.count(node.input(0))) {
        const auto& dims = shapes[node.input(0)];
        const auto rank = static_cast<std::int64_t>(dims.size());
        std::int64_t start = onnx_attr_int(node, "start", 0), end = onnx_attr_int(node, "end", rank);
        start = std::clamp<std::int64_t>(start < 0 ? start + rank : start, 0, rank);
        end = std::clamp<std::int64_t>(end < 0 ? end + rank : end, 0, rank);
        OnnxConst c;
        c.type = onnx::TensorProto_DataType_INT64;
        c.ints.assign(dims.begin() + start, dims.begin() + std::max(start, end));
        c.dims = {static_cast<std::int64_t>(c.ints.size())};
        value = c;
      } else if (node.op_type() != "Clip") {
        std::vector<const OnnxConst*> inputs;
        bool all_constant = node.input_size() > 0;
        for (const auto& in : node.input()) {
          const OnnxConst* c = in.empty() ? nullptr : constant(in);
          if (!in.empty() && !c) all_constant = false;
          inputs.push_back(c);
        }
        if (all_constant) value = onnx_fold(node, inputs);
      }
    }
    if (value) {
      constants[node.output(0)] = std::move(value);
      folded_values.push_back(node.output(0));
      shapes[node.output(0)] = constants[node.output(0)]->dims;
      ++result.constants_folded;
      if (std::find(result.folded_ops.begin(), result.folded_ops.end(), node.op_type()) == result.folded_ops.end())
        result.folded_ops.push_back(node.op_type());
      continue;
    }
    kept.Add()->Swap(&node);
  }
  graph.mutable_node()->Swap(&kept);

  // Clip(x, min, max) with constant bounds -> Clip(x) with attributes, which OpenCV 4.6 reads.
  for (auto& node : *graph.mutable_node()) {
    if (node.op_type() != "Clip" || node.input_size() < 2) continue;
    const std::string lo = node.input(1), hi = node.input_size() > 2 ? node.input(2) : "";
    const OnnxConst* lo_value = lo.empty() ? nullptr : constant(lo);
    const OnnxConst* hi_value = hi.empty() ? nullptr : constant(hi);
    if ((!lo.empty() && (!lo_value || lo_value->count() != 1)) ||
        (!hi.empty() && (!hi_value || hi_value->count() != 1)))
      continue;
    auto add_attribute = [&node](const char* key, double v) {
      onnx::AttributeProto* a = node.add_attribute();
      a->set_name(key);
      a->set_type(onnx::AttributeProto_AttributeType_FLOAT);
      a->set_f(static_cast<float>(v));
    };
    if (lo_value) add_attribute("min", lo_value->real(0));
    if (hi_value) add_attribute("max", hi_value->real(0));
    while (node.input_size() > 1) node.mutable_input()->RemoveLast();
    ++result.clips_rewritten;
  }

  // Folded values still read become initializers; initializers no longer read are dropped.
  std::set<std::string> used(graph_outputs);
  for (const auto& node : graph.node())
    for (const auto& in : node.input()) used.insert(in);
  google::protobuf::RepeatedPtrField<onnx::TensorProto> tensors;
  for (auto& t : *graph.mutable_initializer())
    if (used.count(t.name())) tensors.Add()->Swap(&t);
  for (const auto& v : folded_values)
    if (used.count(v)) *tensors.Add() = onnx_tensor_from(*constants[v], v);
  graph.mutable_initializer()->Swap(&tensors);
  google::protobuf::RepeatedPtrField<onnx::ValueInfoProto> inputs;
  std::set<std::string> dropped_initializers;
  for (const auto& [n, t] : initializers)
    if (!used.count(n)) dropped_initializers.insert(n);
  for (auto& v : *graph.mutable_input())
    if (!dropped_initializers.count(v.name())) inputs.Add()->Swap(&v);
  graph.mutable_input()->Swap(&inputs);

  std::string out;
  if (!model.SerializeToString(&out)) throw Error(name + ": the normalised ONNX model could not be written");
  result.bytes.assign(out.begin(), out.end());
  return result;
}

}  // namespace vprbench::cnn
