#include "vprbench/testing/model_writer.h"

#include <cstring>
#include <fstream>
#include <numeric>
#include <random>

#include "vprbench/core/error.h"
#include "vprbench/technique/cnn/protobuf_wire.h"

namespace vprbench::testing::model_writer {

namespace pb = cnn::pb;  // the library's minimal protobuf wire format (it reads Caffe mean files with it)

namespace {
void write_file(const std::filesystem::path& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw Error(file.string() + ": cannot write model file");
}

std::size_t count_of(const std::vector<std::int64_t>& shape) {
  return std::accumulate(shape.begin(), shape.end(), std::size_t{1},
                         [](std::size_t a, std::int64_t b) { return a * static_cast<std::size_t>(b); });
}
}  // namespace

Tensor random_tensor(std::vector<std::int64_t> shape, std::uint32_t seed, float stddev) {
  Tensor t;
  t.shape = std::move(shape);
  t.values.resize(count_of(t.shape));
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, stddev);
  for (auto& v : t.values) v = normal(rng);
  return t;
}

void write_caffemodel(const std::filesystem::path& file, const std::vector<CaffeLayerBlobs>& layers) {
  // NetParameter.layer = 100; LayerParameter.name = 1, .blobs = 7; BlobProto.data = 5 (packed),
  // .shape = 7 (BlobShape.dim = 1).
  pb::Writer net;
  net.string_field(1, "generated");
  for (const auto& layer : layers) {
    pb::Writer l;
    l.string_field(1, layer.name);
    for (const auto& blob : layer.blobs) {
      if (count_of(blob.shape) != blob.values.size())
        throw Error(file.string() + ": blob of " + layer.name + " has the wrong size");
      pb::Writer b, shape;
      shape.packed_varints(1, blob.shape);
      b.message_field(7, shape);
      b.packed_floats(5, blob.values);
      l.message_field(7, b);
    }
    net.message_field(100, l);
  }
  write_file(file, net.bytes());
}

namespace {
pb::Writer tensor_proto(const std::string& name, const Tensor& t) {
  // TensorProto: dims = 1, data_type = 2 (FLOAT = 1), name = 8, raw_data = 9 (little-endian floats).
  pb::Writer w;
  for (auto d : t.shape) w.varint_field(1, static_cast<std::uint64_t>(d));
  w.varint_field(2, 1);
  w.string_field(8, name);
  std::vector<std::uint8_t> raw(t.values.size() * 4);
  std::memcpy(raw.data(), t.values.data(), raw.size());
  w.bytes_field(9, raw);
  return w;
}

pb::Writer value_info(const std::string& name, const std::vector<std::int64_t>& shape) {
  // ValueInfoProto: name = 1, type = 2; TypeProto.tensor_type = 1; Tensor.elem_type = 1, .shape = 2;
  // TensorShapeProto.dim = 1; Dimension.dim_value = 1.
  pb::Writer tensor;
  tensor.varint_field(1, 1);
  // Always a shape message, possibly without dims: OpenCV's importer asserts that outputs have one.
  pb::Writer dims;
  for (auto d : shape) {
    pb::Writer dim;
    dim.varint_field(1, static_cast<std::uint64_t>(d));
    dims.message_field(1, dim);
  }
  tensor.message_field(2, dims);
  pb::Writer type;
  type.message_field(1, tensor);
  pb::Writer info;
  info.string_field(1, name);
  info.message_field(2, type);
  return info;
}
}  // namespace

void write_onnx(const std::filesystem::path& file, const OnnxGraph& graph) {
  pb::Writer g;
  int index = 0;
  for (const auto& node : graph.nodes) {
    // NodeProto: input = 1, output = 2, name = 3, op_type = 4, attribute = 5.
    pb::Writer n;
    for (const auto& in : node.inputs) n.string_field(1, in);
    for (const auto& out : node.outputs) n.string_field(2, out);
    n.string_field(3, node.op_type + "_" + std::to_string(index++));
    n.string_field(4, node.op_type);
    for (const auto& attr : node.attributes) {
      // AttributeProto: name = 1, f = 2, i = 3, ints = 8, type = 20 (FLOAT 1, INT 2, INTS 7).
      pb::Writer a;
      a.string_field(1, attr.name);
      switch (attr.kind) {
        case OnnxAttribute::Kind::kInt:
          a.varint_field(3, static_cast<std::uint64_t>(attr.ints.at(0)));
          a.varint_field(20, 2);
          break;
        case OnnxAttribute::Kind::kInts:
          for (auto v : attr.ints) a.varint_field(8, static_cast<std::uint64_t>(v));
          a.varint_field(20, 7);
          break;
        case OnnxAttribute::Kind::kFloat:
          a.float_field(2, attr.f);
          a.varint_field(20, 1);
          break;
      }
      n.message_field(5, a);
    }
    g.message_field(1, n);
  }
  g.string_field(2, "generated");
  for (const auto& [name, tensor] : graph.initializers) g.message_field(5, tensor_proto(name, tensor));
  g.message_field(11, value_info(graph.input_name, graph.input_shape));
  for (const auto& out : graph.outputs) g.message_field(12, value_info(out, {}));
  // ModelProto: ir_version = 1, producer_name = 2, graph = 7, opset_import = 8 (OperatorSetIdProto.version = 2).
  pb::Writer model;
  model.varint_field(1, 6);
  model.string_field(2, "vprbench-model-writer");
  model.message_field(7, g);
  pb::Writer opset;
  opset.varint_field(2, 11);
  model.message_field(8, opset);
  write_file(file, model.bytes());
}

OnnxAttribute ints(const std::string& name, std::vector<std::int64_t> values) {
  return {name, OnnxAttribute::Kind::kInts, std::move(values), 0};
}
OnnxAttribute integer(const std::string& name, std::int64_t value) {
  return {name, OnnxAttribute::Kind::kInt, {value}, 0};
}
OnnxAttribute real(const std::string& name, float value) { return {name, OnnxAttribute::Kind::kFloat, {}, value}; }

}  // namespace vprbench::testing::model_writer
