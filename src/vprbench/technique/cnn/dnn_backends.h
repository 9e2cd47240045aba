#pragma once
// The DNN backends and targets this OpenCV build offers, by the spec names of the network techniques
// (`backend=`, `target=`).
#include <string>
#include <utility>
#include <vector>

namespace vprbench::cnn {

// OpenCV's enum values as spec names: "opencv", "cuda", ...; "backend-N" / "target-N" for one unknown here.
std::string dnn_backend_name(int backend);
std::string dnn_target_name(int target);

// "opencv/cpu", "opencv/opencl", "cuda/cuda_fp16", ...: every backend/target pair this build offers.
std::vector<std::pair<std::string, std::string>> dnn_backend_targets();

// Whether a pair is OpenCV's own CPU path (what `backend=default,target=cpu` runs).
bool is_cpu_default(const std::string& backend, const std::string& target);

// Whether this build offers any backend/target other than OpenCV's CPU one.
bool offers_other_than_cpu();

}  // namespace vprbench::cnn
