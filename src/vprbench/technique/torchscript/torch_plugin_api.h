#pragma once
// The boundary between vprbench and its libtorch plugin (libvprbench_torch.so). libtorch takes about a second to
// load (its operator registry runs at load time), so it is never linked into vprbench: torch_model.cc dlopens the
// plugin the first time a torchscript: technique is built, and every other command starts without it. No libtorch
// type crosses this boundary; both sides are built by the same CMake project with the same compiler, so C++ types
// (cv::Mat, std::filesystem::path, vprbench::Error thrown through it) are shared.
#include <filesystem>

#include <opencv2/core.hpp>

namespace vprbench::torchscript {

// Bumped whenever the table below changes, so that a stale plugin is refused rather than called.
inline constexpr int kTorchPluginAbi = 1;

struct TorchPluginApi {
  int abi = kTorchPluginAbi;
  const char* (*version)() = nullptr;  // libtorch's version ("1.13.0")
  // Loads a TorchScript file in eval mode on the CPU; throws vprbench::Error with one line.
  void* (*load)(const std::filesystem::path& file) = nullptr;
  void (*destroy)(void* model) = nullptr;
  // TorchModel::forward's contract (torch_model.h); throws vprbench::Error naming `name`.
  cv::Mat (*forward)(void* model, const std::string& name, const cv::Mat& input) = nullptr;
  void (*set_threads)(int threads) = nullptr;
};

}  // namespace vprbench::torchscript

// The plugin's one exported symbol.
extern "C" const vprbench::torchscript::TorchPluginApi* vprbench_torch_plugin_api();
