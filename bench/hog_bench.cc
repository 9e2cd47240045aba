// HOG: encode time (t_e), matching measured the original's way (t_m: one query against the whole map on
// one thread, per pair) in float32 and float64, and the batched Q x R dgemm matcher.
// Run: build/bench/hog_bench (corridor from shared/ when present).
#include <benchmark/benchmark.h>

#include "bench_data.h"
#include "vprbench/core/parallel.h"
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
