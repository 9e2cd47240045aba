#include "vprbench/technique/cnn/network.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>

#include "vprbench/core/error.h"
#include "vprbench/technique/cnn/onnx_normalise.h"

namespace vprbench::cnn {

namespace {

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& file, const ModelSource& source) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw Error(file.string() + ": model file not found for " + source.technique + " (" + source.where +
                "; see docs/models.md)");
  std::ifstream in(file, std::ios::binary);
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw Error(file.string() + ": cannot read model file for " + source.technique);
  if (bytes.empty()) throw Error(file.string() + ": model file is empty (" + source.technique + ")");
  return bytes;
}

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

// One top-level `layer { ... }` / `layers { ... }` block of a prototxt.
struct PrototxtBlock {
  std::string name;
  std::vector<std::string> tops;
  std::size_t end = 0;  // one past the closing brace
};

// A small scanner for the text format: enough to find top-level blocks and their depth-1 `name`/`top`
// fields, skipping comments and quoted strings (which may hold braces).
std::vector<PrototxtBlock> scan_prototxt(const std::string& text) {
  std::vector<PrototxtBlock> blocks;
  int depth = 0;
  std::string last_key;
  PrototxtBlock current;
  bool in_layer = false;
  std::size_t i = 0;
  auto read_word = [&](std::size_t start) {
    std::size_t j = start;
    while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
    return j;
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      std::size_t j = i + 1;
      std::string value;
      while (j < text.size() && text[j] != c) {
        if (text[j] == '\\' && j + 1 < text.size()) ++j;
        value += text[j++];
      }
      if (in_layer && depth == 1) {
        if (last_key == "name") current.name = value;
        if (last_key == "top") current.tops.push_back(value);
      }
      last_key.clear();
      i = j + 1;
    } else if (c == '{') {
      if (depth == 0) {
        in_layer = last_key == "layer" || last_key == "layers";
        current = PrototxtBlock{};
      }
      ++depth;
      last_key.clear();
      ++i;
    } else if (c == '}') {
      --depth;
      if (depth == 0 && in_layer) {
        current.end = i + 1;
        blocks.push_back(current);
        in_layer = false;
      }
      ++i;
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t j = read_word(i);
      const std::string word = text.substr(i, j - i);
      // A bare word after ':' is a value (an enum such as CONVOLUTION), not a key.
      std::size_t k = j;
      while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
      if (k < text.size() && (text[k] == ':' || text[k] == '{')) last_key = word;
      i = j;
    } else {
      ++i;
    }
  }
  return blocks;
}

const std::map<std::string, int>& backend_names() {
  static const std::map<std::string, int> names = {
      {"default", cv::dnn::DNN_BACKEND_DEFAULT}, {"opencv", cv::dnn::DNN_BACKEND_OPENCV},
      {"halide", cv::dnn::DNN_BACKEND_HALIDE},   {"inference_engine", cv::dnn::DNN_BACKEND_INFERENCE_ENGINE},
      {"vkcom", cv::dnn::DNN_BACKEND_VKCOM},     {"cuda", cv::dnn::DNN_BACKEND_CUDA},
      {"webnn", cv::dnn::DNN_BACKEND_WEBNN},
  };
  return names;
}

const std::map<std::string, int>& target_names() {
  static const std::map<std::string, int> names = {
      {"cpu", cv::dnn::DNN_TARGET_CPU},
      {"opencl", cv::dnn::DNN_TARGET_OPENCL},
      {"opencl_fp16", cv::dnn::DNN_TARGET_OPENCL_FP16},
      {"myriad", cv::dnn::DNN_TARGET_MYRIAD},
      {"vulkan", cv::dnn::DNN_TARGET_VULKAN},
      {"fpga", cv::dnn::DNN_TARGET_FPGA},
      {"cuda", cv::dnn::DNN_TARGET_CUDA},
      {"cuda_fp16", cv::dnn::DNN_TARGET_CUDA_FP16},
  };
  return names;
}

std::string name_of(const std::map<std::string, int>& names, int value) {
  for (const auto& [name, v] : names)
    if (v == value) return name;
  return std::to_string(value);
}

// What to do when OpenCV cannot run an ONNX export of a PyTorch model.
constexpr const char* kTorchScriptHint =
    "for a PyTorch model, save it with torch.jit.save(torch.jit.trace(model.eval(), example), 'model.pt') and use "
    "torchscript:model=model.pt";

}  // namespace

std::string onnx_import_error(const std::string& file, const std::string& opencv_message,
                              const std::string& normalisation) {
  // OpenCV 4.6 names the failing node as "Node [Op@domain]:(onnx_node!name) parse error: reason".
  const std::size_t node = opencv_message.find("Node [");
  if (node != std::string::npos) {
    const std::size_t at = opencv_message.find_first_of("@]", node);
    const std::size_t open = opencv_message.find(":(", node);
    const std::size_t close = open == std::string::npos ? open : opencv_message.find(')', open);
    if (at != std::string::npos && close != std::string::npos) {
      const std::string op = opencv_message.substr(node + 6, at - node - 6);
      std::string name = opencv_message.substr(open + 2, close - open - 2);
      if (name.rfind("onnx_node!", 0) == 0) name = name.substr(10);
      std::string reason = opencv_message.substr(close + 1);
      const std::size_t error = reason.rfind("error: ");
      if (error != std::string::npos) reason = reason.substr(error + 7);
      while (!reason.empty() && (reason.back() == ' ' || reason.back() == '>')) reason.pop_back();
      return file + ": OpenCV " + CV_VERSION + " does not support node '" + name + "' (op " + op + ": " + reason +
             ") after graph normalisation (" + normalisation + "); " + kTorchScriptHint;
    }
  }
  return file + ": OpenCV " + CV_VERSION + " cannot load this ONNX model after graph normalisation (" + normalisation +
         "): " + opencv_message + "; " + kTorchScriptHint;
}

std::pair<int, int> parse_backend_target(const std::string& backend, const std::string& target,
                                         const std::string& technique) {
  const auto b = backend_names().find(lower(backend));
  const auto t = target_names().find(lower(target));
  auto list = [](const std::map<std::string, int>& names) {
    std::string out;
    for (const auto& [name, v] : names) out += (out.empty() ? "" : ", ") + name;
    return out;
  };
  if (b == backend_names().end())
    throw Error(technique + ": unknown backend '" + backend + "' (known: " + list(backend_names()) + ")");
  if (t == target_names().end())
    throw Error(technique + ": unknown target '" + target + "' (known: " + list(target_names()) + ")");
  // The default backend on the CPU always works; anything else must be in what this OpenCV build offers.
  if (b->second == cv::dnn::DNN_BACKEND_DEFAULT && t->second == cv::dnn::DNN_TARGET_CPU) return {b->second, t->second};
  std::string available;
  for (const auto& [be, ta] : cv::dnn::getAvailableBackends()) {
    if ((be == b->second || (b->second == cv::dnn::DNN_BACKEND_DEFAULT && be == cv::dnn::DNN_BACKEND_OPENCV)) &&
        ta == t->second)
      return {b->second, t->second};
    available += (available.empty() ? "" : ", ") + name_of(backend_names(), be) + "/" + name_of(target_names(), ta);
  }
  throw Error(technique + ": this OpenCV build (" + CV_VERSION + ") has no DNN backend/target " + backend + "/" +
              target + " (available: " + available + ")");
}

std::string framework_of(const NetworkOptions& options) {
  const std::string model = lower(options.model.filename().string());
  if (ends_with(model, ".onnx")) return "onnx";
  if (ends_with(model, ".caffemodel")) return "caffe";
  if (ends_with(model, ".pb")) return "tensorflow";
  throw Error(options.model.string() + ": unknown model format (expected .onnx, .caffemodel with a .prototxt, or .pb)");
}

std::string truncate_prototxt(const std::string& text, const std::string& blob, const std::string& file) {
  const auto blocks = scan_prototxt(text);
  std::size_t end = 0;
  for (const auto& block : blocks)
    if (std::find(block.tops.begin(), block.tops.end(), blob) != block.tops.end()) end = block.end;
  if (end == 0) throw Error(file + ": no layer writes blob '" + blob + "'");
  return text.substr(0, end) + "\n";
}

Network::Network(const NetworkOptions& options, const ModelSource& source)
    : framework_(framework_of(options)), model_name_(options.model.filename().string()) {
  std::tie(backend_, target_) = parse_backend_target(options.backend, options.target, source.technique);
  model_bytes_ = read_bytes(options.model, source);
  if (framework_ == "caffe") {
    if (options.config.empty())
      throw Error(options.model.string() + ": a Caffe model needs its prototxt (config=...) for " + source.technique);
    config_bytes_ = read_bytes(options.config, source);
    const std::string text(config_bytes_.begin(), config_bytes_.end());
    for (const auto& block : scan_prototxt(text))
      for (const auto& top : block.tops) blob_layer_[top] = block.name;
    if (!options.truncate_after_blob.empty()) {
      const std::string cut = truncate_prototxt(text, options.truncate_after_blob, options.config.string());
      config_bytes_.assign(cut.begin(), cut.end());
    }
  } else if (!options.config.empty()) {
    config_bytes_ = read_bytes(options.config, source);
  }
  if (framework_ == "onnx") {
    // PyTorch's exports hold nodes OpenCV 4.6 refuses (Identity, Clip with min/max inputs, Shape chains):
    // normalise the graph first (technique/cnn/onnx_normalise.h).
    OnnxNormalisation normalised = normalise_onnx(model_bytes_, options.model.string());
    normalisation_ = normalised.summary();
    model_bytes_ = std::move(normalised.bytes);
  }
  // Build one net now so that a malformed file fails here, with its name, not inside the timed encode.
  try {
    auto net = build();
    // OpenCV names the layer of an intermediate ONNX value "onnx_node_output_0!<value>": accept the value's
    // own name (what Netron and the exporter show) too.
    if (framework_ == "onnx")
      for (const auto& layer : net->getLayerNames()) {
        const auto bang = layer.find('!');
        if (bang != std::string::npos && net->getLayerId(layer.substr(bang + 1)) < 0)
          blob_layer_.emplace(layer.substr(bang + 1), layer);
      }
    release(std::move(net));
  } catch (const cv::Exception& e) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    if (framework_ == "onnx") throw Error(onnx_import_error(options.model.string(), what, normalisation_));
    throw Error(options.model.string() + ": OpenCV cannot load this " + framework_ + " model for " + source.technique +
                ": " + what);
  }
}

std::unique_ptr<cv::dnn::Net> Network::build() const {
  std::unique_ptr<cv::dnn::Net> net;
  if (framework_ == "onnx")
    net = std::make_unique<cv::dnn::Net>(cv::dnn::readNetFromONNX(model_bytes_));
  else if (framework_ == "caffe")
    net = std::make_unique<cv::dnn::Net>(cv::dnn::readNetFromCaffe(config_bytes_, model_bytes_));
  else
    net = std::make_unique<cv::dnn::Net>(cv::dnn::readNetFromTensorflow(model_bytes_, config_bytes_));
  if (net->empty()) throw Error(model_name_ + ": OpenCV built an empty network");
  net->setPreferableBackend(backend_);
  net->setPreferableTarget(target_);
  return net;
}

std::unique_ptr<cv::dnn::Net> Network::acquire() const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!idle_.empty()) {
      auto net = std::move(idle_.back());
      idle_.pop_back();
      return net;
    }
  }
  return build();
}

void Network::release(std::unique_ptr<cv::dnn::Net> net) const {
  std::lock_guard<std::mutex> lock(mutex_);
  idle_.push_back(std::move(net));
}

std::vector<cv::Mat> Network::forward(const cv::Mat& input, const std::vector<std::string>& outputs) const {
  auto net = acquire();
  std::vector<cv::Mat> results;
  try {
    net->setInput(input);
    if (outputs.size() == 1 && outputs[0].empty()) {
      results.push_back(net->forward().clone());
    } else {
      std::vector<cv::String> names;
      for (const auto& name : outputs) names.push_back(layer_for(name));
      std::vector<cv::Mat> blobs;
      net->forward(blobs, names);
      for (auto& blob : blobs) results.push_back(blob.clone());
    }
  } catch (const cv::Exception& e) {
    release(std::move(net));
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    while (!what.empty() && what.back() == ' ') what.pop_back();
    std::string line = model_name_ + ": forward pass failed: " + what;
    if (framework_ == "onnx")
      line.append(" (ONNX graph normalised: ").append(normalisation_).append("; ").append(kTorchScriptHint).append(")");
    throw Error(line);
  }
  release(std::move(net));
  return results;
}

cv::Mat Network::forward(const cv::Mat& input, const std::string& output) const {
  return forward(input, std::vector<std::string>{output}).front();
}

void Network::require_layer(const std::string& name, const std::string& technique) const {
  if (name.empty()) return;
  auto net = acquire();
  const int id = net->getLayerId(layer_for(name));
  release(std::move(net));
  if (id >= 0) return;
  const auto names = layer_names();
  std::string some;
  for (std::size_t i = names.size() > 8 ? names.size() - 8 : 0; i < names.size(); ++i)
    some += (some.empty() ? "" : ", ") + names[i];
  throw Error(model_name_ + ": no layer '" + name + "' for " + technique + " (" + std::to_string(names.size()) +
              " layers; the last: " + some + ")");
}

void Network::warm_up(const cv::Mat& input, const std::vector<std::string>& outputs, int count) const {
  std::vector<std::unique_ptr<cv::dnn::Net>> nets;
  for (int i = 0; i < count; ++i) nets.push_back(acquire());
  for (auto& net : nets) release(std::move(net));
  // Each pooled net runs once; forward() takes them in turn from the back of the pool.
  std::vector<std::unique_ptr<cv::dnn::Net>> ran;
  for (int i = 0; i < count; ++i) {
    forward(input, outputs);
    std::lock_guard<std::mutex> lock(mutex_);
    ran.push_back(std::move(idle_.back()));
    idle_.pop_back();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& net : ran) idle_.push_back(std::move(net));
}

std::string Network::layer_for(const std::string& name) const {
  const auto it = blob_layer_.find(name);
  return it == blob_layer_.end() ? name : it->second;
}

std::vector<std::string> Network::layer_names() const {
  auto net = acquire();
  std::vector<std::string> names;
  for (const auto& n : net->getLayerNames()) names.push_back(n);
  release(std::move(net));
  return names;
}

}  // namespace vprbench::cnn
