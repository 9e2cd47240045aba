#include "vprbench/technique/cohog/cell_matcher.h"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "vprbench/dataset/dataset.h"
#include "vprbench/technique/cohog/cohog.h"
#include "vprbench/technique/cohog/matcher.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/cohog_formula.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::cohog {
namespace {

// A descriptor built from random non-negative cells the way regional_hog builds one: blocks of 2 x 2 cells
// divided by their float32 norm, plus the factors. `zero_every` > 0 zeroes every zero_every-th cell (zero
// blocks arise where four meet).
Descriptor cell_descriptor(int cells_y, int cells_x, int bins, unsigned seed, int zero_every) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 500.0f);
  std::bernoulli_distribution keep(0.8);
  Descriptor d;
  d.aux = make_cell_factors(cells_y, cells_x, bins);
  const CellFactorsView f = cell_factors_view(d.aux);
  const int cells = cells_y * cells_x;
  for (int c = 0; c < cells; ++c)
    for (int k = 0; k < bins; ++k) f.cells[c * bins + k] = (zero_every > 0 && c % zero_every < 4) ? 0.0f : u(rng);
  const int by = cells_y - 1, bx = cells_x - 1;
  d.values.create(by * bx, 4 * bins, CV_32F);
  d.weights.create(1, by * bx, CV_32F);
  for (int y = 0; y < by; ++y)
    for (int x = 0; x < bx; ++x) {
      const int corners[4] = {y * cells_x + x, y * cells_x + x + 1, (y + 1) * cells_x + x, (y + 1) * cells_x + x + 1};
      double sum = 0;
      for (const int c : corners)
        for (int k = 0; k < bins; ++k) sum += static_cast<double>(f.cells[c * bins + k]) * f.cells[c * bins + k];
      const auto norm = static_cast<float>(std::sqrt(sum));
      float* row = d.values.ptr<float>(y * bx + x);
      for (int p = 0; p < 4; ++p)
        for (int k = 0; k < bins; ++k)
          row[p * bins + k] = norm != 0 ? static_cast<float>(f.cells[corners[p] * bins + k] / norm) : 0.0f;
      f.inv_norms[y * bx + x] = norm != 0 ? 1.0f / norm : 0.0f;
      d.weights.at<float>(0, y * bx + x) = (y + x == 0 || keep(rng)) ? 1.0f : 0.0f;  // never all 0
    }
  return d;
}

std::vector<double> scores_with(MatchKernel kernel, const std::vector<Descriptor>& queries,
                                const std::vector<Descriptor>& refs) {
  std::vector<double> out(queries.size() * refs.size());
  match_all_threads(queries, refs, out.data(), 2, nullptr, nullptr, kernel);
  return out;
}

// The shared-cell kernel matches one query at a time against every ref: each such row is timed (t_m from the
// matching, image_technique.h); rows of the block kernels (several queries stacked per GEMM) are not.
TEST(CohogCellMatcher, RowsOfTheSharedCellKernelAreTimedAndOnlyThose) {
  if (!cell_kernel_available(cell_factors_view(cell_descriptor(3, 3, 2, 1, 0).aux)))
    GTEST_SKIP() << "no AVX-512: the shared-cell kernel is not used here";
  std::vector<Descriptor> queries, refs;
  for (unsigned s = 0; s < 5; ++s) queries.push_back(cell_descriptor(9, 11, 8, 60 + s, 0));
  for (unsigned s = 0; s < 7; ++s) refs.push_back(cell_descriptor(9, 11, 8, 70 + s, 0));
  for (const MatchKernel kernel : {MatchKernel::kAuto, MatchKernel::kBlocks}) {
    std::vector<double> out(queries.size() * refs.size()), seconds(queries.size(), -1.0);
    match_all_threads(queries, refs, out.data(), 2, nullptr, seconds.data(), kernel);
    for (const double s : seconds) {
      if (kernel == MatchKernel::kAuto)
        EXPECT_GT(s, 0.0);
      else
        EXPECT_EQ(s, -1.0);  // untouched
    }
  }
}

TEST(CohogCellMatcher, FactorsRoundTripAndRejectMalformed) {
  cv::Mat f = make_cell_factors(4, 5, 3);
  EXPECT_EQ(f.cols, 3 + 4 * 5 * 3 + 3 * 4);
  const ConstCellFactorsView v = cell_factors_view(static_cast<const cv::Mat&>(f));
  EXPECT_EQ(v.cells_y, 4);
  EXPECT_EQ(v.cells_x, 5);
  EXPECT_EQ(v.bins, 3);
  EXPECT_EQ(v.inv_norms - v.cells, 60);
  EXPECT_EQ(cell_factors_view(static_cast<const cv::Mat&>(f.colRange(0, 10).clone())).cells_y, 0);
  EXPECT_EQ(cell_factors_view(cv::Mat()).cells_y, 0);
  // 2 x 2 blocks of 8 bins on a 32 x 32 grid: the kernel's FLOPs, (31^2 + 61) cell-row products of
  // 2 x 8 x 32 x 32 plus 4 x 32 lanes per pair of block rows and ref block.
  EXPECT_DOUBLE_EQ(cell_match_flops_per_pair(32, 32, 8), 1022.0 * 2 * 8 * 32 * 32 + 31.0 * 31 * 31 * 32 * 4);
}

TEST(CohogCellMatcher, SameScoresAsTheBlockMatcherOnOddGrids) {
  if (!cell_kernel_available(cell_factors_view(cell_descriptor(3, 3, 2, 1, 0).aux)))
    GTEST_SKIP() << "no AVX-512: the shared-cell kernel is not used here";
  // Grids narrower and wider than 16 cells, non-square, a 32-wide one, odd bins, zero cells and zero blocks.
  const int grids[][3] = {{2, 2, 1}, {3, 7, 8}, {9, 17, 8}, {6, 32, 5}, {12, 20, 9}};
  for (const auto& g : grids) {
    std::vector<Descriptor> queries, refs;
    for (unsigned s = 0; s < 4; ++s) queries.push_back(cell_descriptor(g[0], g[1], g[2], 10 + s, s == 1 ? 3 : 0));
    for (unsigned s = 0; s < 3; ++s) refs.push_back(cell_descriptor(g[0], g[1], g[2], 20 + s, s == 2 ? 5 : 0));
    const auto cell = scores_with(MatchKernel::kAuto, queries, refs);
    const auto block = scores_with(MatchKernel::kBlocks, queries, refs);
    for (std::size_t q = 0; q < queries.size(); ++q)
      for (std::size_t r = 0; r < refs.size(); ++r) {
        EXPECT_NEAR(cell[q * refs.size() + r], block[q * refs.size() + r], 1e-6) << g[0] << "x" << g[1];
        EXPECT_NEAR(cell[q * refs.size() + r], testing::cohog_formula_score(queries[q], refs[r]), 1e-6)
            << g[0] << "x" << g[1];
      }
  }
}

// The float64 t_m row's matcher: float64 descriptors with float64 factors go through the shared-cell kernel in
// float64, whose scores are the float64 block kernel's.
TEST(CohogCellMatcher, Float64FactorsUseTheFloat64SharedCellKernel) {
  if (!cell_kernel_available(cell_factors_view(cell_descriptor(3, 3, 2, 1, 0).aux)))
    GTEST_SKIP() << "no AVX-512: the shared-cell kernel is not used here";
  const auto to64 = [](const Descriptor& d) {
    Descriptor out;
    d.values.convertTo(out.values, CV_64F);
    d.aux.convertTo(out.aux, CV_64F);
    out.weights = d.weights;
    return out;
  };
  const int grids[][3] = {{2, 2, 1}, {3, 7, 8}, {9, 17, 8}, {6, 32, 5}, {12, 20, 9}};
  for (const auto& g : grids) {
    std::vector<Descriptor> queries, refs, queries64, refs64;
    for (unsigned s = 0; s < 3; ++s) queries.push_back(cell_descriptor(g[0], g[1], g[2], 30 + s, s == 1 ? 3 : 0));
    for (unsigned s = 0; s < 4; ++s) refs.push_back(cell_descriptor(g[0], g[1], g[2], 40 + s, s == 2 ? 5 : 0));
    for (const auto& d : queries) queries64.push_back(to64(d));
    for (const auto& d : refs) refs64.push_back(to64(d));
    const auto cell64 = scores_with(MatchKernel::kAuto, queries64, refs64);
    const auto block64 = scores_with(MatchKernel::kBlocks, queries64, refs64);
    // The block values spoilt, the factors kept: kAuto must read only the factors.
    std::vector<Descriptor> spoilt = refs64;
    for (auto& d : spoilt) d.values = cv::Mat(d.values.size(), CV_64F, cv::Scalar(0.5));
    const auto from_factors = scores_with(MatchKernel::kAuto, queries64, spoilt);
    for (std::size_t i = 0; i < cell64.size(); ++i) {
      EXPECT_NEAR(cell64[i], block64[i], 1e-6) << g[0] << "x" << g[1];  // both rounded to float32 at the end
      EXPECT_EQ(from_factors[i], cell64[i]) << g[0] << "x" << g[1];
    }
  }
}

TEST(CohogCellMatcher, FallsBackWhereFactorsAreMissingOrTooWide) {
  std::vector<Descriptor> queries{cell_descriptor(4, 33, 2, 1, 0)}, refs{cell_descriptor(4, 33, 2, 2, 0)};
  EXPECT_EQ(match_flops_done(queries, refs), match_flops(queries, refs));  // 33 cells wide: block kernel
  std::vector<Descriptor> q2{cell_descriptor(4, 6, 2, 3, 0)}, r2{cell_descriptor(4, 6, 2, 4, 0)};
  r2[0].aux.release();  // one descriptor without its cells (a copy): the whole batch matches the block way
  EXPECT_EQ(match_flops_done(q2, r2), match_flops(q2, r2));
  std::vector<double> out(1);
  match_range(q2, 0, 1, r2, out.data(), 1);
  EXPECT_NEAR(out[0], testing::cohog_formula_score(q2[0], r2[0]), 1e-6);
}

// Every score of the shared-cell kernel against the block kernel on real images: both are float32
// formulations of one formula, so they agree to float32 rounding, and every top-1 is the same.
void expect_same_as_blocks(const char* label, const std::filesystem::path& dir) {
  const Dataset dataset = load_dataset(dir);
  const auto technique = create_technique("cohog");
  const auto* cohog = dynamic_cast<const CohogTechnique*>(technique.get());
  ASSERT_NE(cohog, nullptr);
  auto encode_all = [&](const std::vector<std::filesystem::path>& paths) {
    std::vector<Descriptor> out;
    for (const auto& p : paths) out.push_back(cohog->encode(cv::imread(p.string(), cv::IMREAD_COLOR)));
    return out;
  };
  const auto queries = encode_all(dataset.query_images), refs = encode_all(dataset.ref_images);
  if (!cell_kernel_available(cell_factors_view(queries.front().aux)))
    GTEST_SKIP() << "no AVX-512: the shared-cell kernel is not used here";
  const auto cell = scores_with(MatchKernel::kAuto, queries, refs);
  const auto block = scores_with(MatchKernel::kBlocks, queries, refs);
  const std::size_t num_r = refs.size();
  double max_diff = 0;
  std::size_t top1_equal = 0;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    std::size_t best_cell = 0, best_block = 0;
    for (std::size_t r = 0; r < num_r; ++r) {
      max_diff = std::max(max_diff, std::fabs(cell[q * num_r + r] - block[q * num_r + r]));
      if (cell[q * num_r + r] > cell[q * num_r + best_cell]) best_cell = r;
      if (block[q * num_r + r] > block[q * num_r + best_block]) best_block = r;
    }
    top1_equal += best_cell == best_block ? 1 : 0;
  }
  const double done = match_flops_done(queries, refs), blocks = match_flops(queries, refs);
  std::printf(
      "[ cohog ] %s: shared-cell vs block kernel max |diff| %.3g, top-1 equal %zu/%zu; %.1f GFLOP done "
      "instead of %.1f (%.1f%% fewer)\n",
      label, max_diff, top1_equal, queries.size(), done * 1e-9, blocks * 1e-9, 100.0 * (1 - done / blocks));
  EXPECT_LE(max_diff, 1e-5);
  EXPECT_EQ(top1_equal, queries.size());
  EXPECT_LT(done, 0.5 * blocks);
}

TEST(CohogCellMatcher, CorridorScoresEqualTheBlockKernels) {
  VPRBENCH_REQUIRE_SHARED(dataset_dir, "datasets/corridor");
  expect_same_as_blocks("corridor", dataset_dir);
}

TEST(CohogCellMatcher, GardensThumbnailScoresEqualTheBlockKernels) {
  VPRBENCH_REQUIRE_SHARED(dataset_dir, "datasets/gardenspoint_day_cohog_thumbs");
  expect_same_as_blocks("gardenspoint_day_cohog_thumbs", dataset_dir);
}

}  // namespace
}  // namespace vprbench::cohog
