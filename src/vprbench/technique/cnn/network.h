#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

namespace vprbench::cnn {

// Where a technique's model comes from, for the one-line error when a file is missing.
struct ModelSource {
  std::string technique;  // "alexnet"
  std::string where;      // where the original authors publish it (docs/models.md has the details)
};

// What to load: the weights file, an optional definition (Caffe prototxt, TensorFlow pbtxt), and the
// OpenCV backend/target names as given in the spec (`backend=`, `target=`).
struct NetworkOptions {
  std::filesystem::path model;
  std::filesystem::path config;
  std::string backend = "default";  // default | opencv | cuda | vkcom | halide | inference_engine | webnn
  std::string target = "cpu";       // cpu | opencl | opencl_fp16 | cuda | cuda_fp16 | vulkan | myriad | fpga
  bool chosen_in_spec = false;      // backend= or target= was given (not left to the defaults)
  // Caffe only: the network is cut after the last layer writing this blob, so layers the technique never
  // reads (AlexNet's 234 MB of fully connected weights) are neither allocated nor computed.
  std::string truncate_after_blob;
};

// Resolves "caffe" / "onnx" / "tensorflow" from the file names; throws vprbench::Error otherwise.
std::string framework_of(const NetworkOptions& options);

// Keeps the prototxt text up to and including the last top-level layer whose `top` is `blob` (the in-place
// ReLU after a convolution writes the same blob, so "conv3" keeps relu3). Throws vprbench::Error naming
// `file` when no layer writes `blob`.
std::string truncate_prototxt(const std::string& text, const std::string& blob, const std::string& file);

// A DNN model read once into memory and instantiated once per concurrent caller: cv::dnn::Net is not
// thread-safe, so `forward` borrows a Net from a small pool (building a new one from the in-memory bytes
// when all are busy) and returns it afterwards.
class Network {
 public:
  // Reads the files. A missing file throws "<file>: model file not found for <technique> (<where>)".
  Network(const NetworkOptions& options, const ModelSource& source);

  // Runs `input` (NCHW float32) and returns the named outputs (empty name = the network's last layer),
  // each a float32 blob. Safe to call from several threads.
  std::vector<cv::Mat> forward(const cv::Mat& input, const std::vector<std::string>& outputs) const;
  cv::Mat forward(const cv::Mat& input, const std::string& output) const;

  // Builds `count` nets up front and runs each once on `input`, so that later forwards (the timed encode)
  // pay neither construction nor first-run allocation.
  void warm_up(const cv::Mat& input, const std::vector<std::string>& outputs, int count) const;

  // Throws vprbench::Error naming the model and some of its layers when `name` is not one of them.
  void require_layer(const std::string& name, const std::string& technique) const;
  // For Caffe, the layer to ask for when the caller names a blob (the last layer writing it); else `name`.
  std::string layer_for(const std::string& name) const;
  std::vector<std::string> layer_names() const;
  const std::string& framework() const { return framework_; }
  const std::string& model_name() const { return model_name_; }
  // ONNX: what the graph normalisation changed (OnnxNormalisation::summary); empty for other formats.
  const std::string& normalisation() const { return normalisation_; }

 private:
  std::unique_ptr<cv::dnn::Net> build() const;
  std::unique_ptr<cv::dnn::Net> acquire() const;
  void release(std::unique_ptr<cv::dnn::Net> net) const;

  std::string framework_;
  std::string model_name_;
  std::string normalisation_;
  std::vector<std::uint8_t> model_bytes_;
  std::vector<std::uint8_t> config_bytes_;
  // Caffe: blob -> last layer writing it; ONNX: value name -> OpenCV's layer name for it.
  std::map<std::string, std::string> blob_layer_;
  int backend_ = 0;
  int target_ = 0;
  mutable std::mutex mutex_;
  mutable std::vector<std::unique_ptr<cv::dnn::Net>> idle_;
};

// The one-line error for an ONNX model OpenCV cannot import: names the node and op OpenCV stopped at (from its
// message) and suggests torchscript:.
std::string onnx_import_error(const std::string& file, const std::string& opencv_message,
                              const std::string& normalisation);

// Parses backend / target names and checks the OpenCV build offers the pair; throws vprbench::Error
// listing what is available otherwise.
std::pair<int, int> parse_backend_target(const std::string& backend, const std::string& target,
                                         const std::string& technique);

}  // namespace vprbench::cnn
