// DenseVLAD encoding (t_e), the reference and the library's path in one binary so that the ratio is measured on
// the same machine at the same moment: vlfeat's vl_dsift + whole-scale matrices + sgemm assignment (`Vlfeat`,
// testing/densevlad_vlfeat.h) against our flat-window dense SIFT streamed in blocks into the library's VLAD
// (`Fast`: the fused assignment kernel on AVX-512). One thread (as every encode worker runs), the default grid
// (640 x 480, bin sizes 4/6/8/10, step 2).
// Run: build/bench/densevlad_bench (a corridor image from shared/ when present, else a synthetic one).
// The words are 128 descriptors of the image itself (the cost of the assignment does not depend on which
// words they are); no whitening (its 16384 x P product is the same in both paths).
#include <benchmark/benchmark.h>

#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "vprbench/core/parallel.h"
#include "vprbench/io/image_io.h"
#include "vprbench/technique/densevlad/densevlad.h"
#include "vprbench/testing/densevlad_vlfeat.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::bench {
namespace {

const cv::Mat& bench_image() {
  static const cv::Mat image = [] {
    const auto shared = testing::shared_dir();
    if (shared && std::filesystem::exists(*shared / "datasets/corridor/query/0.jpg"))
      return read_image_bgr(*shared / "datasets/corridor/query/0.jpg");
    std::fprintf(stderr, "shared/datasets/corridor not found: benchmarking on a synthetic 640x480 image\n");
    cv::Mat img(480, 640, CV_8UC3);
    cv::RNG rng(1);
    rng.fill(img, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(img, img, cv::Size(0, 0), 2.0);
    return img;
  }();
  return image;
}

const densevlad::DenseVladModel& bench_model() {
  static const densevlad::DenseVladModel model = [] {
    densevlad::DenseVladModel m;
    const cv::Mat grey = densevlad::prepare_grey_image(bench_image(), m.sift);
    const cv::Mat d = densevlad::dense_sift_one_scale(grey, 10, 10, m.sift);
    m.centroids = cv::Mat(128, 128, CV_32F);
    for (int k = 0; k < 128; ++k) d.row(k * (d.rows / 128)).copyTo(m.centroids.row(k));
    return m;
  }();
  return model;
}

// One scale's descriptors (state.range(0) = bin size), without VLAD.
void BM_DenseSiftScaleVlfeat(benchmark::State& state) {
  const densevlad::DenseSiftOptions o;
  const cv::Mat grey = densevlad::prepare_grey_image(bench_image(), o);
  ScopedLibraryThreads single(1, 1);
  for (auto _ : state)
    benchmark::DoNotOptimize(testing::dense_sift_one_scale_vlfeat(grey, static_cast<int>(state.range(0)), 10, o));
}
BENCHMARK(BM_DenseSiftScaleVlfeat)->Arg(4)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_DenseSiftScaleFast(benchmark::State& state) {
  const densevlad::DenseSiftOptions o;
  const cv::Mat grey = densevlad::prepare_grey_image(bench_image(), o);
  ScopedLibraryThreads single(1, 1);
  for (auto _ : state)
    benchmark::DoNotOptimize(densevlad::dense_sift_one_scale(grey, static_cast<int>(state.range(0)), 10, o));
}
BENCHMARK(BM_DenseSiftScaleFast)->Arg(4)->Arg(10)->Unit(benchmark::kMillisecond);

// The whole encode of one image before whitening: decode excluded, grey + resize + 4 scales + VLAD.
void BM_DenseVladEncodeVlfeat(benchmark::State& state) {
  const auto& model = bench_model();
  ScopedLibraryThreads single(1, 1);
  for (auto _ : state) benchmark::DoNotOptimize(testing::image_vlad_vlfeat(bench_image(), model, model.sift));
}
BENCHMARK(BM_DenseVladEncodeVlfeat)->Unit(benchmark::kMillisecond);

void BM_DenseVladEncodeFast(benchmark::State& state) {
  const auto& model = bench_model();
  ScopedLibraryThreads single(1, 1);
  for (auto _ : state) benchmark::DoNotOptimize(densevlad::image_vlad(bench_image(), model, model.sift));
}
BENCHMARK(BM_DenseVladEncodeFast)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vprbench::bench

BENCHMARK_MAIN();
