// Per-image encode time (t_e) of the `cnn` technique on the real MobileNetV2 (shared/models/
// mobilenet_v2_nsfwjs) with block_10_project_BN + GeM, and the part of it spent outside OpenCV's forward
// (pre-processing and pooling). Run: VPRBENCH_SHARED=/path/to/shared build/bench/cnn_bench
#include <benchmark/benchmark.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include <opencv2/core/utility.hpp>

#include "vprbench/io/image_io.h"
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/test_support.h"

namespace {

using vprbench::cnn::CnnTechnique;

struct Fixture {
  std::unique_ptr<CnnTechnique> technique;
  cv::Mat image;
  bool ok = false;
};

Fixture& fixture() {
  static Fixture f = [] {
    Fixture out;
    const auto shared = vprbench::testing::shared_dir();
    if (!shared) return out;
    const auto model = *shared / "models/mobilenet_v2_nsfwjs/model.onnx";
    const auto image = *shared / "datasets/corridor/query/0.jpg";
    if (!std::filesystem::exists(model) || !std::filesystem::exists(image)) return out;
    auto t = vprbench::create_technique("cnn:model=" + model.string() + ",layer=block_10_project_BN,pool=gem:p=3");
    out.technique.reset(dynamic_cast<CnnTechnique*>(t.release()));
    out.image = vprbench::read_image_bgr(image);
    out.ok = out.technique != nullptr;
    return out;
  }();
  return f;
}

// t_e as evaluate() measures it: one image, one thread, OpenCV single-threaded.
void BM_EncodeOneThread(benchmark::State& state) {
  auto& f = fixture();
  if (!f.ok) return state.SkipWithError("shared/models/mobilenet_v2_nsfwjs not found");
  cv::setNumThreads(1);
  for (auto _ : state) benchmark::DoNotOptimize(f.technique->encode(f.image));
  cv::setNumThreads(-1);
}
BENCHMARK(BM_EncodeOneThread)->Unit(benchmark::kMillisecond)->UseRealTime();

// One image with OpenCV's own threads on every core.
void BM_EncodeOpenCvThreads(benchmark::State& state) {
  auto& f = fixture();
  if (!f.ok) return state.SkipWithError("shared/models/mobilenet_v2_nsfwjs not found");
  cv::setNumThreads(-1);
  for (auto _ : state) benchmark::DoNotOptimize(f.technique->encode(f.image));
}
BENCHMARK(BM_EncodeOpenCvThreads)->Unit(benchmark::kMillisecond)->UseRealTime();

// Throughput as evaluate() runs it: one image per core at once, OpenCV single-threaded; reported as wall
// time per image (the pool hands each thread its own cv::dnn::Net).
void BM_EncodeAllCoresPerImage(benchmark::State& state) {
  auto& f = fixture();
  if (!f.ok) return state.SkipWithError("shared/models/mobilenet_v2_nsfwjs not found");
  cv::setNumThreads(1);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (auto _ : state) {
    std::vector<std::thread> workers;
    for (int i = 0; i < cores; ++i)
      workers.emplace_back([&] { benchmark::DoNotOptimize(f.technique->encode(f.image)); });
    for (auto& w : workers) w.join();
  }
  state.SetItemsProcessed(state.iterations() * cores);
  state.counters["ms_per_image"] = benchmark::Counter(static_cast<double>(state.iterations() * cores),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  cv::setNumThreads(-1);
}
BENCHMARK(BM_EncodeAllCoresPerImage)->Unit(benchmark::kMillisecond)->UseRealTime();

// The parts outside the forward pass, one thread: pre-processing, and pooling + L2.
void BM_PreprocessOnly(benchmark::State& state) {
  auto& f = fixture();
  if (!f.ok) return state.SkipWithError("shared/models/mobilenet_v2_nsfwjs not found");
  cv::setNumThreads(1);
  for (auto _ : state) benchmark::DoNotOptimize(f.technique->input_blob(f.image));
  cv::setNumThreads(-1);
}
BENCHMARK(BM_PreprocessOnly)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_ForwardOnly(benchmark::State& state) {
  auto& f = fixture();
  if (!f.ok) return state.SkipWithError("shared/models/mobilenet_v2_nsfwjs not found");
  cv::setNumThreads(1);
  const cv::Mat blob = f.technique->input_blob(f.image);
  for (auto _ : state) benchmark::DoNotOptimize(f.technique->layer_output(blob));
  cv::setNumThreads(-1);
}
BENCHMARK(BM_ForwardOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PoolOnly(benchmark::State& state) {
  auto& f = fixture();
  if (!f.ok) return state.SkipWithError("shared/models/mobilenet_v2_nsfwjs not found");
  cv::setNumThreads(1);
  const cv::Mat features = f.technique->layer_output(f.technique->input_blob(f.image));
  for (auto _ : state) benchmark::DoNotOptimize(f.technique->describe_features(features));
  cv::setNumThreads(-1);
}
BENCHMARK(BM_PoolOnly)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
