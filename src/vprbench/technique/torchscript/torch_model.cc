// The only file that includes libtorch (its headers take long to compile): compiled with VPRBENCH_HAVE_TORCH
// when CMake found libtorch, as a stub that says so otherwise. Kept out of the unity batches.
#include "vprbench/technique/torchscript/torch_model.h"

#include <algorithm>
#include <vector>

#include "vprbench/core/error.h"

#ifdef VPRBENCH_HAVE_TORCH
#include <ATen/Parallel.h>
#include <torch/script.h>
#include <torch/version.h>
#endif

namespace vprbench::torchscript {

#ifdef VPRBENCH_HAVE_TORCH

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
}  // namespace

struct TorchModel::Impl {
  std::string name;
  torch::jit::Module module;
};

bool TorchModel::available() { return true; }
std::string TorchModel::version() { return TORCH_VERSION; }

TorchModel::TorchModel(const std::filesystem::path& file) : impl_(std::make_unique<Impl>()) {
  impl_->name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw Error(file.string() + ": model file not found for torchscript");
  try {
    impl_->module = torch::jit::load(file.string(), torch::kCPU);
    impl_->module.eval();
  } catch (const c10::Error& e) {
    throw Error(file.string() + ": not a TorchScript file (torch.jit.load: " + torch_one_line(e) +
                "); write one with torch.jit.save(torch.jit.trace(model.eval(), example), FILE)");
  } catch (const std::exception& e) {
    throw Error(file.string() + ": not a TorchScript file (torch.jit.load: " + std::string(e.what()) + ")");
  }
}

TorchModel::~TorchModel() = default;

void TorchModel::set_threads(int threads) { at::set_num_threads(std::max(1, threads)); }

cv::Mat TorchModel::forward(const cv::Mat& input) const {
  CV_Assert(input.isContinuous() && input.depth() == CV_32F);
  std::vector<std::int64_t> sizes(input.size.p, input.size.p + input.dims);
  try {
    c10::InferenceMode guard;
    // from_blob does not copy: `input` outlives the forward.
    at::Tensor x = torch::from_blob(const_cast<float*>(input.ptr<float>()), sizes, torch::kFloat32);
    // Module::forward is not const, but running a loaded module from several threads is supported.
    auto& module = const_cast<torch::jit::Module&>(impl_->module);
    c10::IValue out = module.forward({x});
    if (out.isTuple()) {
      const auto& items = out.toTupleRef().elements();
      if (items.empty()) throw Error(impl_->name + ": the model returned an empty tuple");
      out = items[0];
    } else if (out.isList()) {
      const auto items = out.toListRef();
      if (items.empty()) throw Error(impl_->name + ": the model returned an empty list");
      out = items[0];
    }
    if (!out.isTensor())
      throw Error(impl_->name + ": the model returned a " + out.tagKind() +
                  ", not a tensor (torchscript reads a tensor, or the first of a tuple or list)");
    const at::Tensor y = out.toTensor().to(torch::kCPU, torch::kFloat32).contiguous();
    if (y.dim() < 1 || y.dim() > 8)
      throw Error(impl_->name + ": the model's output has shape " + torch_shape_text(y) + ", which no pooling takes");
    std::vector<int> dims(y.sizes().begin(), y.sizes().end());
    if (dims.size() == 1) dims.insert(dims.begin(), 1);
    cv::Mat result(static_cast<int>(dims.size()), dims.data(), CV_32F);
    std::copy_n(y.data_ptr<float>(), y.numel(), result.ptr<float>());
    return result;
  } catch (const c10::Error& e) {
    throw Error(impl_->name + ": forward pass failed: " + torch_one_line(e));
  }
}

#else  // no libtorch

struct TorchModel::Impl {};

namespace {
[[noreturn]] void torch_missing() {
  throw Error(
      "torchscript: this build of vprbench has no libtorch (install libtorch-dev, scripts/install-deps.sh, and "
      "re-run cmake)");
}
}  // namespace

bool TorchModel::available() { return false; }
std::string TorchModel::version() { return ""; }
TorchModel::TorchModel(const std::filesystem::path&) { torch_missing(); }
TorchModel::~TorchModel() = default;
void TorchModel::set_threads(int) {}
cv::Mat TorchModel::forward(const cv::Mat&) const { torch_missing(); }

#endif

}  // namespace vprbench::torchscript
