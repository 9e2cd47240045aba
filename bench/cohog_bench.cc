// CoHOG: encode time (t_e), matching time measured the original's way (t_m: one query against the whole
// map on one thread, per pair), the batched Q x R matcher, and sgemm on the same blocks as the reference
// rate the matcher is judged against. Run: build/bench/cohog_bench (corridor from shared/ when present).
#include <cblas.h>

#include <benchmark/benchmark.h>

#include "bench_data.h"
#include "vprbench/core/parallel.h"
#include "vprbench/technique/cohog/cohog.h"
#include "vprbench/technique/cohog/matcher.h"
#include "vprbench/technique/registry.h"

namespace vprbench::bench {
namespace {

const CohogTechnique& technique() {
  static const auto t = create_technique("cohog");
  return dynamic_cast<const CohogTechnique&>(*t);
}

const EncodedSet& corridor() {
  static const EncodedSet set = encode_corridor(technique());
  return set;
}

// The query side of every GEMM the matcher runs: all queries' kept blocks, stacked.
const std::vector<float>& stacked_kept_blocks() {
  static const std::vector<float> rows = [] {
    std::vector<float> out;
    for (const auto& q : corridor().queries)
      for (int i = 0; i < q.values.rows; ++i)
        if (q.weights.at<float>(0, i) != 0)
          out.insert(out.end(), q.values.ptr<float>(i), q.values.ptr<float>(i) + q.values.cols);
    return out;
  }();
  return rows;
}

void BM_CohogEncode(benchmark::State& state) {
  const cv::Mat& image = corridor().query_images.front();
  ScopedLibraryThreads single(1, 1);
  for (auto _ : state) benchmark::DoNotOptimize(technique().encode(image));
}
// Threads(2): two images at once, one per core, as eval encodes (the cores share the cache and memory).
BENCHMARK(BM_CohogEncode)->Unit(benchmark::kMillisecond)->UseRealTime()->ThreadRange(1, 2);

// t_m the original's way: match_one of one query against all R refs on one thread; time / R per pair.
// Arg kernel: 0 = the default (the shared-cell kernel where available), 1 = sgemm + row max on blocks, 2 = the
// fused AVX-512 block kernel. "GFLOPs" counts the block formulation's FLOPs (the same work for every
// kernel, so rates compare as speeds); "GFLOPs_done" the FLOPs the kernel actually performs.
// The benchmarks call the matcher with the kernel; CohogTechnique (what eval runs) always takes kAuto = kernel:0.
cohog::MatchKernel kernel_of(std::int64_t arg) {
  return arg == 0 ? cohog::MatchKernel::kAuto : arg == 1 ? cohog::MatchKernel::kSgemm : cohog::MatchKernel::kBlocks;
}

void BM_CohogMatchOnePerPair(benchmark::State& state) {
  const auto& set = corridor();
  const cohog::MatchKernel kernel = kernel_of(state.range(0));
  std::vector<double> row(set.refs.size());
  ScopedLibraryThreads single(1, 1);
  std::size_t q = 0;
  double flops = 0, done = 0;
  for (auto _ : state) {
    // As CohogTechnique::match_one: the query alone against every ref.
    const std::vector<Descriptor> one{set.queries[q]};
    cohog::match_range(one, 0, 1, set.refs, row.data(), set.refs.size(), nullptr, kernel);
    flops += cohog::match_flops(one, set.refs);
    done += cohog::match_flops_done(one, set.refs, kernel);
    q = (q + 1) % set.queries.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * set.refs.size()));  // pairs
  state.counters["GFLOPs"] = benchmark::Counter(flops * 1e-9, benchmark::Counter::kIsRate);
  state.counters["GFLOPs_done"] = benchmark::Counter(done * 1e-9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CohogMatchOnePerPair)
    ->ArgName("kernel")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The whole Q x R matrix, batched, on `threads` threads: the matcher's effective GFLOP/s.
void BM_CohogMatchAll(benchmark::State& state) {
  const auto& set = corridor();
  const int threads = static_cast<int>(state.range(0));
  const cohog::MatchKernel kernel = kernel_of(state.range(1));
  ScoreMatrix out(set.queries.size(), set.refs.size());
  // As CohogTechnique::match_all.
  for (auto _ : state)
    cohog::match_all_threads(set.queries, set.refs, out.values.data(), threads, nullptr, nullptr, kernel);
  const double flops = cohog::match_flops(set.queries, set.refs);
  const double done = cohog::match_flops_done(set.queries, set.refs, kernel);
  state.counters["GFLOPs"] =
      benchmark::Counter(flops * 1e-9 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["GFLOPs_done"] =
      benchmark::Counter(done * 1e-9 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["kept_blocks_per_query"] =
      static_cast<double>(stacked_kept_blocks().size() / 32) / static_cast<double>(set.queries.size());
}
BENCHMARK(BM_CohogMatchAll)
    ->ArgNames({"threads", "kernel"})
    ->Args({1, 0})
    ->Args({1, 2})
    ->Args({2, 0})
    ->Args({2, 2})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Reference: sgemm alone on exactly the blocks the matcher multiplies (every kept query block against
// every ref's 961 blocks, in the matcher's row tiles), on `threads` threads, no row max.
void BM_SgemmSameBlocks(benchmark::State& state) {
  const auto& set = corridor();
  const auto& rows = stacked_kept_blocks();
  const int depth = set.refs.front().values.cols, n = set.refs.front().values.rows;
  const std::size_t total_rows = rows.size() / static_cast<std::size_t>(depth);
  const std::size_t tiles = (total_rows + cohog::kTileRows - 1) / cohog::kTileRows;
  const int threads = static_cast<int>(state.range(0));
  ScopedLibraryThreads single(1, 1);
  for (auto _ : state)
    parallel_for_index(tiles, threads, [&](std::size_t t) {
      thread_local std::vector<float> c;
      c.resize(static_cast<std::size_t>(cohog::kTileRows) * static_cast<std::size_t>(n));
      const int m = static_cast<int>(std::min<std::size_t>(cohog::kTileRows, total_rows - t * cohog::kTileRows));
      for (const auto& ref : set.refs) {
        cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasTrans, m, n, depth, 1.0f,
                    rows.data() + t * cohog::kTileRows * depth, depth, ref.values.ptr<float>(), depth, 0.0f, c.data(),
                    n);
        benchmark::DoNotOptimize(c.data());
      }
    });
  const double flops = 2.0 * static_cast<double>(total_rows) * n * depth * static_cast<double>(set.refs.size());
  state.counters["GFLOPs"] =
      benchmark::Counter(flops * 1e-9 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SgemmSameBlocks)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Reference: a large square sgemm (the machine's sgemm peak) with OpenBLAS on `threads` threads.
void BM_SgemmSquare(benchmark::State& state) {
  const int n = 1024;
  const int threads = static_cast<int>(state.range(0));
  std::vector<float> a(static_cast<std::size_t>(n) * n, 0.5f), b(a), c(a.size());
  ScopedLibraryThreads blas(1, threads);
  for (auto _ : state) {
    cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasTrans, n, n, n, 1.0f, a.data(), n, b.data(), n, 0.0f, c.data(), n);
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["GFLOPs"] =
      benchmark::Counter(2.0 * n * n * n * 1e-9 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SgemmSquare)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace vprbench::bench

BENCHMARK_MAIN();
