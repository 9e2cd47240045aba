// HOG: encode time (t_e; BM_HogEncodeOpenCV is encode before FastHog, with OpenCV's HOGDescriptor), matching measured
// the original's way (t_m: one query against the whole map on one thread, per pair) in float32 and float64, and the
// batched Q x R dgemm matcher. Run: build/bench/hog_bench (corridor from shared/ when present).
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "bench_data.h"
#include "vprbench/core/parallel.h"
#include "vprbench/technique/hog/fast_hog.h"
#include "vprbench/technique/hog/hog.h"
#include "vprbench/technique/registry.h"

namespace vprbench::bench {
namespace {

const HogTechnique& technique() {
  static const auto t = create_technique("hog");
  return dynamic_cast<const HogTechnique&>(*t);
}

const EncodedSet& corridor() {
  static const EncodedSet set = encode_corridor(technique());
  return set;
}

void BM_HogEncode(benchmark::State& state) {
  const cv::Mat& image = corridor().query_images.front();
  ScopedLibraryThreads single(1, 1);
  for (auto _ : state) benchmark::DoNotOptimize(technique().encode(image));
}
BENCHMARK(BM_HogEncode)->Unit(benchmark::kMillisecond)->UseRealTime();

// "Before": encode as it was until FastHog, the resize and then OpenCV's HOGDescriptor::compute.
void BM_HogEncodeOpenCV(benchmark::State& state) {
  const cv::Mat& image = corridor().query_images.front();
  const cv::HOGDescriptor hog(cv::Size(512, 512), cv::Size(16, 16), cv::Size(8, 8), cv::Size(16, 16), 9);
  ScopedLibraryThreads single(1, 1);
  for (auto _ : state) {
    cv::Mat resized;
    cv::resize(image, resized, cv::Size(512, 512), 0, 0, cv::INTER_LINEAR);
    std::vector<float> values;
    hog.compute(resized, values);
    Descriptor d;
    d.values = cv::Mat(values, true).reshape(1, 1);
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_HogEncodeOpenCV)->Unit(benchmark::kMillisecond)->UseRealTime();

// The parts of encode: the resize alone, and FastHog alone on the resized image.
void BM_HogEncodeResizeOnly(benchmark::State& state) {
  const cv::Mat& image = corridor().query_images.front();
  ScopedLibraryThreads single(1, 1);
  cv::Mat resized;
  for (auto _ : state) {
    cv::resize(image, resized, cv::Size(512, 512), 0, 0, cv::INTER_LINEAR);
    benchmark::DoNotOptimize(resized.data);
  }
}
BENCHMARK(BM_HogEncodeResizeOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_HogEncodeFastHogOnly(benchmark::State& state) {
  cv::Mat resized;
  cv::resize(corridor().query_images.front(), resized, cv::Size(512, 512), 0, 0, cv::INTER_LINEAR);
  const FastHog fast(512, 16, 8, 16, 9);
  std::vector<float> out(fast.dims());
  for (auto _ : state) {
    fast.compute(resized, out.data());
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_HogEncodeFastHogOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

void match_one_per_pair(benchmark::State& state, const std::vector<Descriptor>& queries,
                        const std::vector<Descriptor>& refs) {
  std::vector<double> row(refs.size());
  ScopedLibraryThreads single(1, 1);
  std::size_t q = 0;
  for (auto _ : state) {
    technique().match_one(queries[q], refs, row.data(), Protocol::kStandard);
    q = (q + 1) % queries.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * refs.size()));  // pairs per second
}

void BM_HogMatchOnePerPair(benchmark::State& state) { match_one_per_pair(state, corridor().queries, corridor().refs); }
BENCHMARK(BM_HogMatchOnePerPair)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_HogMatchOnePerPairFloat64(benchmark::State& state) {
  static const auto to64 = [](const std::vector<Descriptor>& in) {
    std::vector<Descriptor> out;
    for (const auto& d : in) out.push_back(technique().to_float64(d));
    return out;
  };
  static const std::vector<Descriptor> queries = to64(corridor().queries), refs = to64(corridor().refs);
  match_one_per_pair(state, queries, refs);
}
BENCHMARK(BM_HogMatchOnePerPairFloat64)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_HogMatchAll(benchmark::State& state) {
  const auto& set = corridor();
  ScoreMatrix out(set.queries.size(), set.refs.size());
  for (auto _ : state)
    technique().match_all(set.queries, set.refs, out, static_cast<int>(state.range(0)), Protocol::kStandard, nullptr);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * set.queries.size() * set.refs.size()));
}
BENCHMARK(BM_HogMatchAll)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace vprbench::bench

BENCHMARK_MAIN();
