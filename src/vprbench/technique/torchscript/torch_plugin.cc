// The libtorch plugin (libvprbench_torch.so, torch_plugin_api.h): the only file that includes libtorch, whose
// headers take long to compile and whose library takes a second to load. vprbench dlopens it on first use.
#include <algorithm>
#include <string>
#include <vector>

#include <ATen/Parallel.h>
#include <torch/script.h>
#include <torch/version.h>

#include "vprbench/core/error.h"
#include "vprbench/technique/torchscript/torch_plugin_api.h"

namespace vprbench::torchscript {
namespace {

// c10::Error messages carry a backtrace after the first line: keep the message alone, on one line.
std::string torch_one_line(const c10::Error& e) {
  std::string text = e.what_without_backtrace();
  const auto newline = text.find('\n');
  if (newline != std::string::npos) text.resize(newline);
  return text;
}

std::string torch_shape_text(const at::Tensor& t) {
  std::string text = "(";
  for (int i = 0; i < t.dim(); ++i) text += (i ? ", " : "") + std::to_string(t.size(i));
  return text + ")";
}

const char* torch_plugin_version() { return TORCH_VERSION; }

void* torch_plugin_load(const std::filesystem::path& file) {
  auto module = std::make_unique<torch::jit::Module>();
  try {
    *module = torch::jit::load(file.string(), torch::kCPU);
    module->eval();
  } catch (const c10::Error& e) {
    throw Error(file.string() + ": not a TorchScript file (torch.jit.load: " + torch_one_line(e) +
                "); write one with torch.jit.save(torch.jit.trace(model.eval(), example), FILE)");
  } catch (const std::exception& e) {
    throw Error(file.string() + ": not a TorchScript file (torch.jit.load: " + std::string(e.what()) + ")");
  }
  return module.release();
}

void torch_plugin_destroy(void* model) { delete static_cast<torch::jit::Module*>(model); }

void torch_plugin_set_threads(int threads) { at::set_num_threads(std::max(1, threads)); }

cv::Mat torch_plugin_forward(void* model, const std::string& name, const cv::Mat& input) {
  CV_Assert(input.isContinuous() && input.depth() == CV_32F);
  std::vector<std::int64_t> sizes(input.size.p, input.size.p + input.dims);
  try {
    c10::InferenceMode guard;
    // from_blob does not copy: `input` outlives the forward.
    at::Tensor x = torch::from_blob(const_cast<float*>(input.ptr<float>()), sizes, torch::kFloat32);
    // Running a loaded module from several threads is supported.
    auto& module = *static_cast<torch::jit::Module*>(model);
    c10::IValue out = module.forward({x});
    if (out.isTuple()) {
      const auto& items = out.toTupleRef().elements();
      if (items.empty()) throw Error(name + ": the model returned an empty tuple");
      out = items[0];
    } else if (out.isList()) {
      const auto items = out.toListRef();
      if (items.empty()) throw Error(name + ": the model returned an empty list");
      out = items[0];
    }
    if (!out.isTensor())
      throw Error(name + ": the model returned a " + out.tagKind() +
                  ", not a tensor (torchscript reads a tensor, or the first of a tuple or list)");
    const at::Tensor y = out.toTensor().to(torch::kCPU, torch::kFloat32).contiguous();
    if (y.dim() < 1 || y.dim() > 8)
      throw Error(name + ": the model's output has shape " + torch_shape_text(y) + ", which no pooling takes");
    std::vector<int> dims(y.sizes().begin(), y.sizes().end());
    if (dims.size() == 1) dims.insert(dims.begin(), 1);
    cv::Mat result(static_cast<int>(dims.size()), dims.data(), CV_32F);
    std::copy_n(y.data_ptr<float>(), y.numel(), result.ptr<float>());
    return result;
  } catch (const c10::Error& e) {
    throw Error(name + ": forward pass failed: " + torch_one_line(e));
  }
}

}  // namespace
}  // namespace vprbench::torchscript

extern "C" const vprbench::torchscript::TorchPluginApi* vprbench_torch_plugin_api() {
  using namespace vprbench::torchscript;
  static const TorchPluginApi api{kTorchPluginAbi,      torch_plugin_version, torch_plugin_load,
                                  torch_plugin_destroy, torch_plugin_forward, torch_plugin_set_threads};
  return &api;
}
