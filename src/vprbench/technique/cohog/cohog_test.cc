#include "vprbench/technique/cohog/cohog.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/core/test_support.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/io/npy.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/search/query_ranking.h"
#include "vprbench/technique/registry.h"

namespace vprbench {
namespace {

TEST(CohogTechnique, DefaultsAreTheOriginals) {
  const auto technique = create_technique("cohog");
  EXPECT_EQ(technique->spec(), "cohog:size=512,cell=16,bins=8,et=0.4,entropy_size=100,entropy_radius=5");
  auto* cohog = dynamic_cast<CohogTechnique*>(technique.get());
  ASSERT_NE(cohog, nullptr);
  cv::Mat image(120, 160, CV_8UC3);
  cv::randu(image, 0, 256);
  const Descriptor d = cohog->encode(image);
  EXPECT_EQ(d.values.rows, 961);
  EXPECT_EQ(d.values.cols, 32);
  EXPECT_EQ(d.weights.total(), 961u);
  const DescriptorInfo info = cohog->describe(d);
  EXPECT_EQ(info.dims, 961u * 32);
  EXPECT_EQ(info.bytes, 961u * 32 * 4 + 961 * 4);
}

TEST(CohogTechnique, ParametersChangeTheGrid) {
  const auto technique = create_technique("cohog:cell=32,bins=4");
  auto* cohog = dynamic_cast<CohogTechnique*>(technique.get());
  ASSERT_NE(cohog, nullptr);
  cv::Mat image(60, 80, CV_8UC3);
  cv::randu(image, 0, 256);
  const Descriptor d = cohog->encode(image);
  EXPECT_EQ(d.values.rows, 15 * 15);
  EXPECT_EQ(d.values.cols, 16);
}

TEST(CohogTechnique, BadParametersAreOneClearError) {
  EXPECT_THROW(create_technique("cohog:cel=8"), Error);
  EXPECT_THROW(create_technique("cohog:bins=7"), Error);
  EXPECT_THROW(create_technique("cohog:et=1.5"), Error);
  EXPECT_THROW(create_technique("cohog:cell=400"), Error);
}

TEST(CohogTechnique, BlankImageScoresNaN) {
  const auto technique = create_technique("cohog");
  auto* cohog = dynamic_cast<CohogTechnique*>(technique.get());
  cv::Mat textured(120, 160, CV_8UC3);
  cv::randu(textured, 0, 256);
  const std::vector<Descriptor> refs{cohog->encode(textured), cohog->encode(cv::Mat(120, 160, CV_8UC3, cv::Scalar(0, 0, 0)))};
  double row[2];
  cohog->match_one(refs[0], refs, row);
  EXPECT_NEAR(row[0], 1.0, 1e-6);  // an image against itself: every kept block finds itself
  EXPECT_TRUE(std::isnan(row[1]));
}

// Fidelity against the original code run today on corridor (see shared/reference_outputs/original_today).
TEST(CohogFidelity, CorridorMatchesTheOriginalRunToday) {
  VPRBENCH_REQUIRE_SHARED(dataset_dir, "datasets/corridor");
  VPRBENCH_REQUIRE_SHARED(reference, "reference_outputs/original_today/corridor_CoHOG_similarity.npy");
  const Dataset dataset = load_dataset(dataset_dir);
  const auto technique = create_technique("cohog");
  const TechniqueOutput out = technique->evaluate(dataset, RunContext{});
  const NpyArray expected = read_npy(reference);
  ASSERT_EQ(expected.shape, (std::vector<std::size_t>{out.scores.rows, out.scores.cols}));
  const std::vector<double> e = expected.to_doubles();
  double max_diff = 0;
  std::size_t top1_equal = 0;
  for (std::size_t q = 0; q < out.scores.rows; ++q) {
    std::size_t ours = 0, theirs = 0;
    for (std::size_t r = 0; r < out.scores.cols; ++r) {
      max_diff = std::max(max_diff, std::fabs(out.scores.at(q, r) - e[q * out.scores.cols + r]));
      if (out.scores.at(q, r) > out.scores.at(q, ours)) ours = r;
      if (e[q * out.scores.cols + r] > e[q * out.scores.cols + theirs]) theirs = r;
    }
    top1_equal += ours == theirs;
  }
  std::printf("[ cohog ] corridor vs original today: max |diff| %.3g, top-1 equal %zu/%zu\n", max_diff, top1_equal,
              out.scores.rows);
  EXPECT_LT(max_diff, 1e-4);
  EXPECT_GE(top1_equal, 110u);
  ASSERT_TRUE(out.timing.encode_s_per_image && out.timing.match_s_per_pair && out.timing.match_s_per_pair_float64);
  std::printf("[ cohog ] t_e %.2f ms, t_m %.3f ms/pair (float64 %.3f ms), encode wall %.3f s, match wall %.3f s\n",
              *out.timing.encode_s_per_image * 1e3, *out.timing.match_s_per_pair * 1e3,
              *out.timing.match_s_per_pair_float64 * 1e3, *out.timing.encode_wall_s, *out.timing.match_wall_s);

  // AUC-PR under the vprbench protocol: 0.6924 for the original's matrix today.
  MetricsOptions options;
  options.protocol = Protocol::kVprBench;
  const auto rankings = rank_queries(out.scores, dataset.ground_truth, 20);
  const Metrics metrics = compute_metrics(rankings, dataset.ground_truth, out.scores.cols, out.timing, options);
  ASSERT_TRUE(metrics.auc_pr.value) << metrics.auc_pr.undefined_reason;
  std::printf("[ cohog ] AUC-PR (vprbench protocol) %.4f\n", *metrics.auc_pr.value);
  EXPECT_NEAR(*metrics.auc_pr.value, 0.6924, 0.002);

  // Reported, not asserted: the distance to the authors' own (older) matrix.
  const auto authors_path = *dataset_dir_root / "reference_outputs/vprbench_precomputed/corridor/CoHOG/similarity.npy";
  if (std::filesystem::exists(authors_path)) {
    const std::vector<double> a = read_npy(authors_path).to_doubles();
    double authors_diff = 0;
    for (std::size_t i = 0; i < a.size() && i < out.scores.values.size(); ++i)
      authors_diff = std::max(authors_diff, std::fabs(out.scores.values[i] - a[i]));
    std::printf("[ cohog ] corridor vs the authors' precomputed matrix: max |diff| %.3g\n", authors_diff);
  }
}

}  // namespace
}  // namespace vprbench
