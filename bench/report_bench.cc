// Time to build the HTML report (all figures as PNG + SVG, exemplar grids, leaderboards) for 10 techniques
// x 2 datasets of synthetic results (docs/report.md states the figure). The OUTDIR is generated once.
#include <filesystem>
#include <random>

#include <benchmark/benchmark.h>

#include "vprbench/report/html_report.h"
#include "vprbench/testing/synthetic_results.h"

namespace {

const std::filesystem::path& outdir() {
  static const std::filesystem::path dir = [] {
    auto d =
        std::filesystem::temp_directory_path() / ("vprbench_report_bench_" + std::to_string(std::random_device{}()));
    vprbench::testing::write_synthetic_outdir(d);  // 10 techniques x {111, 200 queries}, with images
    return d;
  }();
  return dir;
}

void BM_WriteReport10x2(benchmark::State& state) {
  for (auto _ : state) (void)vprbench::write_report_files(outdir());
}
BENCHMARK(BM_WriteReport10x2)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_WriteReport10x2NoExemplars(benchmark::State& state) {
  vprbench::ReportOptions options;
  options.exemplars = false;
  for (auto _ : state) (void)vprbench::write_report_files(outdir(), options);
}
BENCHMARK(BM_WriteReport10x2NoExemplars)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  std::filesystem::remove_all(outdir(), ec);
  return 0;
}
