// ONNX graph normalisation before OpenCV reads a model: libonnx's protobuf classes and shape inference. Kept out
// of the unity batches (its own compile definitions, ONNX_NAMESPACE and ONNX_ML, come from CMakeLists.txt).
#include "vprbench/technique/cnn/onnx_normalise.h"

#include <onnx/onnx_pb.h>
#include <onnx/shape_inference/implementation.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "vprbench/core/error.h"
#include "vprbench/technique/cnn/onnx_constants.h"
#include "vprbench/technique/cnn/onnx_fold.h"

namespace vprbench::cnn {

namespace {

// The value of a Constant node.
std::optional<OnnxConst> constant_node_value(const onnx::NodeProto& node) {
  for (const auto& a : node.attribute()) {
    if (a.name() == "value") return OnnxConst::from_tensor(a.t());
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
int remove_identities(onnx::GraphProto& graph) {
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
  result.identities_removed = remove_identities(graph);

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
      it = constants.emplace(value, OnnxConst::from_tensor(*init->second)).first;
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
        value = constant_node_value(node);
      } else if (node.op_type() == "Shape" && node.input_size() == 1 && shapes.count(node.input(0))) {
        const auto& dims = shapes[node.input(0)];
        const auto rank = static_cast<std::int64_t>(dims.size());
        std::int64_t start = attribute_int(node, "start", 0), end = attribute_int(node, "end", rank);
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
        if (all_constant) value = fold_onnx_node(node, inputs);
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
    if (used.count(v)) *tensors.Add() = constants[v]->to_tensor(v);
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
