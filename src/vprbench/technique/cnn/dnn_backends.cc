#include "vprbench/technique/cnn/dnn_backends.h"

#include <map>

#include <opencv2/dnn.hpp>

namespace vprbench::cnn {

std::string dnn_backend_name(int backend) {
  static const std::map<int, std::string> names = {
      {cv::dnn::DNN_BACKEND_DEFAULT, "default"}, {cv::dnn::DNN_BACKEND_OPENCV, "opencv"},
      {cv::dnn::DNN_BACKEND_HALIDE, "halide"},   {cv::dnn::DNN_BACKEND_INFERENCE_ENGINE, "inference_engine"},
      {cv::dnn::DNN_BACKEND_VKCOM, "vkcom"},     {cv::dnn::DNN_BACKEND_CUDA, "cuda"},
      {cv::dnn::DNN_BACKEND_WEBNN, "webnn"}};
  const auto it = names.find(backend);
  return it == names.end() ? "backend-" + std::to_string(backend) : it->second;
}

std::string dnn_target_name(int target) {
  static const std::map<int, std::string> names = {{cv::dnn::DNN_TARGET_CPU, "cpu"},
                                                   {cv::dnn::DNN_TARGET_OPENCL, "opencl"},
                                                   {cv::dnn::DNN_TARGET_OPENCL_FP16, "opencl_fp16"},
                                                   {cv::dnn::DNN_TARGET_MYRIAD, "myriad"},
                                                   {cv::dnn::DNN_TARGET_VULKAN, "vulkan"},
                                                   {cv::dnn::DNN_TARGET_FPGA, "fpga"},
                                                   {cv::dnn::DNN_TARGET_CUDA, "cuda"},
                                                   {cv::dnn::DNN_TARGET_CUDA_FP16, "cuda_fp16"}};
  const auto it = names.find(target);
  return it == names.end() ? "target-" + std::to_string(target) : it->second;
}

std::vector<std::pair<std::string, std::string>> dnn_backend_targets() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [backend, target] : cv::dnn::getAvailableBackends())
    out.emplace_back(dnn_backend_name(backend), dnn_target_name(target));
  return out;
}

bool is_cpu_default(const std::string& backend, const std::string& target) {
  return target == "cpu" && (backend == "opencv" || backend == "default");
}

bool offers_other_than_cpu() {
  for (const auto& [backend, target] : dnn_backend_targets())
    if (!is_cpu_default(backend, target)) return true;
  return false;
}

}  // namespace vprbench::cnn
