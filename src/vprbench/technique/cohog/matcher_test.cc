#include "vprbench/technique/cohog/matcher.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "vprbench/technique/cohog/max_dot_kernel.h"
#include "vprbench/testing/cohog_formula.h"

namespace vprbench::cohog {
namespace {

Descriptor make(std::initializer_list<std::initializer_list<float>> blocks, std::vector<float> weights = {}) {
  Descriptor d;
  d.values.create(static_cast<int>(blocks.size()), static_cast<int>(blocks.begin()->size()), CV_32F);
  int i = 0;
  for (const auto& b : blocks) {
    int k = 0;
    for (const float v : b) d.values.at<float>(i, k++) = v;
    ++i;
  }
  if (!weights.empty()) d.weights = cv::Mat(weights, true).reshape(1, 1);
  return d;
}

TEST(CohogMatcher, HandWorkedScores) {
  // Query blocks (1,0), (0,1), (0.6,0.8) with goodness 1, 0, 1.
  const std::vector<Descriptor> queries{make({{1, 0}, {0, 1}, {0.6f, 0.8f}}, {1, 0, 1})};
  // Ref 0 blocks (0.8,0.6), (0,1): best matches 0.8 for (1,0), 0.96 for (0.6,0.8): mean 0.88.
  // Ref 1 block (1,0): 1 and 0.6: mean 0.8. The block with goodness 0 never counts.
  const std::vector<Descriptor> refs{make({{0.8f, 0.6f}, {0, 1}}), make({{1, 0}})};
  double out[2];
  match_range(queries, 0, 1, refs, out, 2);
  EXPECT_EQ(out[0], static_cast<double>(0.88f));  // rounded to float32, as the original's confusion_vector
  EXPECT_EQ(out[1], static_cast<double>(0.8f));
  EXPECT_EQ(match_flops(queries, refs), 2.0 * 2 * 3 * 2);  // 2 kept x 3 ref blocks x depth 2
}

TEST(CohogMatcher, NaNWhenNoBlockIsKeptOrAnImageIsBlank) {
  const float nan = std::nanf("");
  const std::vector<Descriptor> queries{make({{1, 0}}, {0}), make({{nan, nan}}, {1}), make({{1, 0}}, {1})};
  const std::vector<Descriptor> refs{make({{1, 0}}), make({{nan, nan}})};
  double out[3 * 2];
  match_range(queries, 0, 3, refs, out, 2);
  EXPECT_TRUE(std::isnan(out[0]) && std::isnan(out[1]));  // nothing kept: 0/0
  EXPECT_TRUE(std::isnan(out[2]) && std::isnan(out[3]));  // blank query
  EXPECT_EQ(out[4], 1.0);
  EXPECT_TRUE(std::isnan(out[5]));  // blank ref
}

std::vector<Descriptor> random_set(std::size_t n, int blocks, int depth, unsigned seed, bool weights) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  std::bernoulli_distribution keep(0.7);
  std::vector<Descriptor> out(n);
  for (auto& d : out) {
    d.values.create(blocks, depth, CV_32F);
    for (int i = 0; i < blocks; ++i) {
      double sq = 0;
      for (int k = 0; k < depth; ++k) {
        d.values.at<float>(i, k) = g(rng);
        sq += d.values.at<float>(i, k) * d.values.at<float>(i, k);
      }
      for (int k = 0; k < depth; ++k)
        d.values.at<float>(i, k) = static_cast<float>(d.values.at<float>(i, k) / std::sqrt(sq));
    }
    if (weights) {
      d.weights.create(1, blocks, CV_32F);
      for (int i = 0; i < blocks; ++i) d.weights.at<float>(0, i) = keep(rng) ? 1.0f : 0.0f;
    }
  }
  return out;
}

class CohogMatcherKernels : public ::testing::TestWithParam<MatchKernel> {};

TEST_P(CohogMatcherKernels, BatchedThreadsMatchTheNaiveFormula) {
  const MatchKernel kernel = GetParam();
  if (kernel == MatchKernel::kAuto && !max_dot_kernel_available()) GTEST_SKIP() << "no AVX-512: fused kernel not used";
  // Enough kept blocks for several batches, partial row groups and partial ref tiles (270 = 22 x 12 + 6).
  const auto queries = random_set(13, 300, 32, 7, true);
  const auto refs = random_set(5, 270, 32, 8, false);
  std::vector<double> all(13 * 5), one(5);
  match_all_threads(queries, refs, all.data(), 2, nullptr, nullptr, kernel);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    match_range(queries, q, q + 1, refs, one.data(), 5, nullptr, kernel);
    for (std::size_t r = 0; r < refs.size(); ++r) {
      const double expected = testing::cohog_formula_score(queries[q], refs[r]);
      EXPECT_NEAR(all[q * 5 + r], expected, 1e-6) << q << "," << r;
      EXPECT_NEAR(all[q * 5 + r], one[r], 2e-7);  // GEMM tiles differ: float32 rounding may differ
    }
  }
  // float64 descriptors (the paper's float64 t_m row) go through dgemm and agree.
  std::vector<Descriptor> q64(1), r64;
  queries[0].values.convertTo(q64[0].values, CV_64F);
  q64[0].weights = queries[0].weights;
  for (const auto& r : refs) {
    r64.emplace_back();
    r.values.convertTo(r64.back().values, CV_64F);
  }
  match_range(q64, 0, 1, r64, one.data(), 5, nullptr, kernel);
  for (std::size_t r = 0; r < refs.size(); ++r)
    EXPECT_NEAR(one[r], testing::cohog_formula_score(queries[0], refs[r]), 1e-7);
}

INSTANTIATE_TEST_SUITE_P(BothKernels, CohogMatcherKernels, ::testing::Values(MatchKernel::kAuto, MatchKernel::kSgemm));

TEST(CohogMatcher, OddDepthsAndTinyRefsWork) {
  // Depth 3, refs of 1 and 13 blocks: the fused kernel's tails.
  const auto queries = random_set(3, 37, 3, 11, true);
  const auto refs = std::vector<Descriptor>{random_set(1, 1, 3, 12, false)[0], random_set(1, 13, 3, 13, false)[0]};
  std::vector<double> out(3 * 2);
  match_all_threads(queries, refs, out.data(), 2);
  for (std::size_t q = 0; q < 3; ++q)
    for (std::size_t r = 0; r < 2; ++r)
      EXPECT_NEAR(out[q * 2 + r], testing::cohog_formula_score(queries[q], refs[r]), 1e-6);
}

}  // namespace
}  // namespace vprbench::cohog
