#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

// Writes small model files with given (typically random) weights: Caffe .caffemodel blobs for a prototxt,
// and ONNX graphs of a few operators. They make test models with the published architectures' layer
// names and shapes when the real weights are not at hand, and need no Caffe, ONNX or protobuf library.
namespace vprbench::testing::model_writer {

struct Tensor {
  std::vector<std::int64_t> shape;
  std::vector<float> values;  // C order, product(shape) values
};

// Tensor of `shape` filled with N(0, stddev^2) values from a seeded generator.
Tensor random_tensor(std::vector<std::int64_t> shape, std::uint32_t seed, float stddev = 0.05f);

// A NetParameter holding, per layer name, its blobs (weights, bias). OpenCV takes the layers' structure
// from the prototxt and their blobs from this file, matched by name.
struct CaffeLayerBlobs {
  std::string name;
  std::vector<Tensor> blobs;
};
void write_caffemodel(const std::filesystem::path& file, const std::vector<CaffeLayerBlobs>& layers);

// An ONNX graph (opset 11) of nodes over named values; initializers are the weights.
struct OnnxAttribute {
  std::string name;
  enum class Kind { kInt, kInts, kFloat } kind = Kind::kInt;
  std::vector<std::int64_t> ints;
  float f = 0;
};
struct OnnxNode {
  std::string op_type;
  std::vector<std::string> inputs, outputs;
  std::vector<OnnxAttribute> attributes;
};
struct OnnxGraph {
  std::string input_name = "input";
  std::vector<std::int64_t> input_shape;  // N, C, H, W
  std::vector<OnnxNode> nodes;
  std::map<std::string, Tensor> initializers;
  std::vector<std::string> outputs;  // graph outputs (shape left unspecified)
};
void write_onnx(const std::filesystem::path& file, const OnnxGraph& graph);

// Helpers for the usual nodes.
OnnxAttribute ints(const std::string& name, std::vector<std::int64_t> values);
OnnxAttribute integer(const std::string& name, std::int64_t value);
OnnxAttribute real(const std::string& name, float value);

}  // namespace vprbench::testing::model_writer
