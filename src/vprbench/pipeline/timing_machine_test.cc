// The machine record of `vprbench timing`: every field a timing result needs to be judged is filled from this machine.
#include <regex>

#include <gtest/gtest.h>
#include <opencv2/core/version.hpp>

#include "vprbench/pipeline/timing_machine.h"

namespace vprbench {
namespace {

TEST(TimingMachine, RecordsCpuBlasOpenCvAndLoad) {
  const auto m = pipeline::probe_timing_machine();
  EXPECT_FALSE(m.cpu_model.empty());
  EXPECT_GE(m.logical_cores, 1u);
  EXPECT_FALSE(m.cache.empty());
  EXPECT_EQ(m.threads_used, 1);
  EXPECT_NE(m.blas_library.find("blas"), std::string::npos) << m.blas_library;  // the build links OpenBLAS
  EXPECT_FALSE(m.blas_core.empty());
  EXPECT_NE(m.blas_config.find("OpenBLAS"), std::string::npos) << m.blas_config;
  EXPECT_GE(m.blas_threads, 1);
  EXPECT_EQ(m.opencv_version, CV_VERSION);
  ASSERT_FALSE(m.dnn_backends.empty());
  bool other = false;
  for (const auto& b : m.dnn_backends) other = other || !(b == "opencv/cpu" || b == "default/cpu");
  EXPECT_EQ(m.dnn_cpu_only, !other);
  EXPECT_TRUE(std::regex_match(m.load_before, std::regex(R"([0-9.]+ [0-9.]+ [0-9.]+)"))) << m.load_before;
}

}  // namespace
}  // namespace vprbench
