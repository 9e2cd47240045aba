#pragma once
#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace vprbench::torchscript {

// A TorchScript module loaded with libtorch. This header holds no libtorch type (pimpl): the libtorch headers
// are slow to compile and are included by torch_model.cc alone. In a build without libtorch every function
// but `available` throws vprbench::Error saying so.
class TorchModel {
 public:
  // Whether this build has libtorch.
  static bool available();
  // The libtorch version of this build ("1.13.1"), or "" without libtorch.
  static std::string version();

  // Reads a file written by torch.jit.save (traced or scripted) in eval mode, on the CPU. Throws
  // vprbench::Error "<file>: not a TorchScript file (...)" when libtorch cannot load it.
  explicit TorchModel(const std::filesystem::path& file);
  ~TorchModel();
  TorchModel(const TorchModel&) = delete;
  TorchModel& operator=(const TorchModel&) = delete;

  // Runs the module on a 1 x C x H x W float32 blob under inference mode and returns its output as a
  // float32 cv::Mat of the output's dimensions (a tensor, or the first tensor of a tuple/list). Safe to call
  // from several threads. Throws vprbench::Error naming the file on a failed forward or a non-tensor output.
  cv::Mat forward(const cv::Mat& input) const;

  // Sets libtorch's intra-op threads for the calling thread (at::set_num_threads): 1 inside the encode pool.
  static void set_threads(int threads);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vprbench::torchscript
