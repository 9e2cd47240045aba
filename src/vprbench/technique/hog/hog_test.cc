#include "vprbench/technique/hog/hog.h"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/io/npy.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/search/query_ranking.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/create_as.h"
#include "vprbench/testing/fidelity_support.h"
#include "vprbench/testing/technique_scores.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

TEST(HogParams, DefaultsAreTheOriginalsAndGive35721Dims) {
  auto hog = testing::create_as<HogTechnique>("hog");
  EXPECT_EQ(hog->spec(), "hog:size=512,block=16,stride=8,cell=16,bins=9");
  cv::Mat image(120, 160, CV_8UC3, cv::Scalar(10, 200, 30));
  cv::randu(image, 0, 255);
  const Descriptor d = hog->encode(image);
  EXPECT_EQ(d.values.total(), 35721u);  // 63 x 63 blocks x 1 cell x 9 bins
  EXPECT_EQ(d.values.type(), CV_32F);
  EXPECT_EQ(hog->describe(d).bytes, 35721u * 4);
}

TEST(HogParams, PaperBlock32VariantGives34596Dims) {
  // 34,596 = 31 x 31 blocks x (2 x 2 cells) x 9 bins: block 32 with a stride of 16.
  HogParams p;
  p.block = 32;
  p.stride = 16;
  EXPECT_EQ(p.dims(), 34596u);
  auto hog = testing::create_as<HogTechnique>("hog:block=32,stride=16");
  cv::Mat image(64, 64, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::randu(image, 0, 255);
  EXPECT_EQ(hog->encode(image).values.total(), 34596u);
  // With the default stride 8, block 32 gives 61 x 61 x 4 x 9.
  p.stride = 8;
  EXPECT_EQ(p.dims(), 133956u);
}

TEST(HogParams, BadParametersAreOneClearError) {
  EXPECT_THROW(create_technique("hog:cel=8"), Error);
  try {
    create_technique("hog:block=24,cell=16");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("block (24) must be a multiple of cell (16)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(create_technique("hog:stride=7"), Error);  // 496 is not a multiple of 7
  EXPECT_THROW(create_technique("hog:size=abc"), Error);
  EXPECT_THROW(create_technique("hog:block=1024"), Error);
  try {
    create_technique("hog:size=64,bins=2");  // one cell per block, 2 bins: cv::HOGDescriptor::compute would crash
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("block histogram of 2 values"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(create_technique("hog:size=64,bins=4"));
}

TEST(HogMatch, CosineOfAHandWorkedPair) {
  const cv::Mat a = (cv::Mat_<float>(1, 3) << 1, 2, 3);
  const cv::Mat b = (cv::Mat_<float>(1, 3) << 4, 5, 6);
  EXPECT_NEAR(hog_cosine(a, b), 32.0 / (std::sqrt(14.0) * std::sqrt(77.0)), 1e-15);
}

// Random non-negative descriptors with a length that exercises the SIMD tail.
std::vector<Descriptor> random_descriptors(std::size_t n, int dims, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::vector<Descriptor> out(n);
  for (auto& d : out) {
    d.values.create(1, dims, CV_32F);
    for (int k = 0; k < dims; ++k) d.values.at<float>(0, k) = u(rng);
  }
  return out;
}

double naive_cosine(const cv::Mat& a, const cv::Mat& b) {
  long double ab = 0, aa = 0, bb = 0;
  for (int k = 0; k < a.cols; ++k) {
    const long double x = a.at<float>(0, k), y = b.at<float>(0, k);
    ab += x * y;
    aa += x * x;
    bb += y * y;
  }
  return static_cast<double>(ab / (std::sqrt(aa) * std::sqrt(bb)));
}

TEST(HogMatch, MatchOneAndMatchAllAgreeWithANaiveLoop) {
  auto hog = testing::create_as<HogTechnique>("hog");
  const auto queries = random_descriptors(7, 1001, 1), refs = random_descriptors(9, 1001, 2);
  ScoreMatrix all(queries.size(), refs.size());
  hog->match_all(queries, refs, all, 2, Protocol::kStandard, nullptr);
  std::vector<double> row(refs.size());
  for (std::size_t q = 0; q < queries.size(); ++q) {
    hog->match_one(queries[q], refs, row.data(), Protocol::kStandard);
    for (std::size_t r = 0; r < refs.size(); ++r) {
      const double expected = naive_cosine(queries[q].values, refs[r].values);
      EXPECT_NEAR(row[r], expected, 1e-13);
      EXPECT_NEAR(all.at(q, r), expected, 1e-13);
    }
  }
  // The float64 path gives the same.
  const Descriptor q64 = hog->to_float64(queries[0]);
  std::vector<Descriptor> refs64;
  for (const auto& r : refs) refs64.push_back(hog->to_float64(r));
  hog->match_one(q64, refs64, row.data(), Protocol::kStandard);
  for (std::size_t r = 0; r < refs.size(); ++r)
    EXPECT_NEAR(row[r], naive_cosine(queries[0].values, refs[r].values), 1e-13);
}

TEST(HogMatch, ZeroDescriptorScoresNaNAsTheOriginal) {
  auto hog = testing::create_as<HogTechnique>("hog");
  auto queries = random_descriptors(2, 40, 3);
  const auto refs = random_descriptors(3, 40, 4);
  queries[1].values.setTo(0);
  ScoreMatrix all(2, 3);
  hog->match_all(queries, refs, all, 1, Protocol::kStandard, nullptr);
  EXPECT_FALSE(std::isnan(all.at(0, 0)));
  for (std::size_t r = 0; r < 3; ++r) EXPECT_TRUE(std::isnan(all.at(1, r)));
}

// Fidelity against the original code run today on corridor (see shared/reference_outputs/original_today).
TEST(HogFidelity, CorridorMatchesTheOriginalRunToday) {
  VPRBENCH_REQUIRE_SHARED(dataset_dir, "datasets/corridor");
  VPRBENCH_REQUIRE_SHARED(reference, "reference_outputs/original_today/corridor_HOG_similarity.npy");
  const Dataset dataset = load_dataset(dataset_dir);
  auto hog = testing::create_as<HogTechnique>("hog");
  RunContext context;
  const auto out = testing::evaluate_whole(*hog, dataset, context);
  const NpyArray expected = read_npy(reference);
  ASSERT_EQ(expected.shape, (std::vector<std::size_t>{out.scores.rows, out.scores.cols}));
  const auto [max_diff, top1_equal] = testing::compare_scores(out.scores, expected.to_doubles());
  std::printf("[ hog ] corridor vs original today: max |diff| %.3g, top-1 equal %zu/%zu\n", max_diff, top1_equal,
              out.scores.rows);
  EXPECT_LT(max_diff, 1e-5);
  EXPECT_EQ(top1_equal, out.scores.rows);
  ASSERT_TRUE(out.timing.encode_s_per_image && out.timing.match_s_per_pair && out.timing.match_s_per_pair_float64);
  std::printf("[ hog ] t_e %.3f ms, t_m %.2f us/pair (float64 %.2f us), encode wall %.3f s, match wall %.4f s\n",
              *out.timing.encode_s_per_image * 1e3, *out.timing.match_s_per_pair * 1e6,
              *out.timing.match_s_per_pair_float64 * 1e6, *out.timing.encode_wall_s, *out.timing.match_wall_s);

  // AUC-PR under the vprbench protocol: 0.6547 for the original's matrix today.
  const MetricValue auc_pr = testing::vprbench_auc_pr(out, dataset);
  ASSERT_TRUE(auc_pr.value) << auc_pr.undefined_reason;
  std::printf("[ hog ] AUC-PR (vprbench protocol) %.4f\n", *auc_pr.value);
  EXPECT_NEAR(*auc_pr.value, 0.6547, 0.002);

  // Reported, not asserted: the distance to the authors' own (older) matrix.
  testing::report_distance("hog", out.scores,
                           *dataset_dir_root / "reference_outputs/vprbench_precomputed/corridor/HOG/similarity.npy");
}

}  // namespace
}  // namespace vprbench
