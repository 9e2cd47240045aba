// The torchscript technique's model, through the libtorch plugin (torch_plugin_api.h): dlopened the first time a
// model is loaded, so that no other command pays libtorch's second of start-up. Where no plugin can be loaded,
// every function but `available` throws vprbench::Error saying why, in one line.
#include "vprbench/technique/torchscript/torch_model.h"

#include <cstdlib>
#include <mutex>
#include <vector>

#include "vprbench/core/error.h"
#include "vprbench/core/plugin_paths.h"
#include "vprbench/technique/torchscript/torch_plugin_api.h"

namespace vprbench::torchscript {
namespace {

constexpr const char* kTorchPluginFile = "libvprbench_torch.so";

struct LoadedTorchPlugin {
  const TorchPluginApi* api = nullptr;
  std::string why_not;  // when api is null: the paths tried and what dlopen said
};

// $VPRBENCH_TORCH_PLUGIN (tried first), beside the executable, the build folder (core/plugin_paths.h).
PluginSearch torch_plugin_search() { return {"VPRBENCH_TORCH_PLUGIN", kTorchPluginFile}; }

const LoadedTorchPlugin& torch_plugin() {
  static const LoadedTorchPlugin loaded = [] {
    LoadedTorchPlugin result;
#ifndef VPRBENCH_WITH_TORCH
    result.why_not =
        "this build of vprbench has no libtorch (install libtorch-dev, scripts/install-deps.sh, and re-run cmake)";
    return result;
#else
    const PluginApiLookup found = load_plugin_api(torch_plugin_search(), "vprbench_torch_plugin_api", kTorchPluginAbi);
    result.api = static_cast<const TorchPluginApi*>(found.api);
    if (!found.api)
      result.why_not =
          "this build's libtorch plugin (" + std::string(kTorchPluginFile) + ") could not be loaded" +
          (found.found_any ? ": " + found.tried : std::string(" (not found; set VPRBENCH_TORCH_PLUGIN=FILE)"));
    return result;
#endif
  }();
  return loaded;
}

const TorchPluginApi& torch_api() {
  const LoadedTorchPlugin& plugin = torch_plugin();
  if (!plugin.api) throw Error("torchscript: " + plugin.why_not);
  return *plugin.api;
}

}  // namespace

struct TorchModel::Impl {
  std::string name;
  void* model = nullptr;
};

bool TorchModel::available() { return torch_plugin().api != nullptr; }
std::string TorchModel::version() { return available() ? torch_plugin().api->version() : ""; }

TorchModel::TorchModel(const std::filesystem::path& file) : impl_(std::make_unique<Impl>()) {
  const TorchPluginApi& api = torch_api();
  impl_->name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw Error(file.string() + ": model file not found for torchscript");
  impl_->model = api.load(file);
}

TorchModel::~TorchModel() {
  if (impl_ && impl_->model) torch_plugin().api->destroy(impl_->model);
}

void TorchModel::set_threads(int threads) {
  if (available()) torch_plugin().api->set_threads(threads);
}

cv::Mat TorchModel::forward(const cv::Mat& input) const {
  return torch_api().forward(impl_->model, impl_->name, input);
}

}  // namespace vprbench::torchscript
