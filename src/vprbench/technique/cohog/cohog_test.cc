#include "vprbench/technique/cohog/cohog.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/io/npy.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/search/query_ranking.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/fidelity_support.h"
#include "vprbench/testing/technique_scores.h"
#include "vprbench/testing/test_support.h"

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
  const std::vector<Descriptor> refs{cohog->encode(textured),
                                     cohog->encode(cv::Mat(120, 160, CV_8UC3, cv::Scalar(0, 0, 0)))};
  double row[2];
  cohog->match_one(refs[0], refs, row, Protocol::kStandard);
  EXPECT_NEAR(row[0], 1.0, 1e-6);  // an image against itself: every kept block finds itself
  EXPECT_TRUE(std::isnan(row[1]));
}

// Fidelity against the original code run today on corridor (see shared/reference_outputs/original_today).
TEST(CohogFidelity, CorridorMatchesTheOriginalRunToday) {
  VPRBENCH_REQUIRE_SHARED(dataset_dir, "datasets/corridor");
  VPRBENCH_REQUIRE_SHARED(reference, "reference_outputs/original_today/corridor_CoHOG_similarity.npy");
  const Dataset dataset = load_dataset(dataset_dir);
  const auto technique = create_technique("cohog");
  const auto out = testing::evaluate_whole(*technique, dataset);
  const NpyArray expected = read_npy(reference);
  ASSERT_EQ(expected.shape, (std::vector<std::size_t>{out.scores.rows, out.scores.cols}));
  const auto [max_diff, top1_equal] = testing::compare_scores(out.scores, expected.to_doubles());
  std::printf("[ cohog ] corridor vs original today: max |diff| %.3g, top-1 equal %zu/%zu\n", max_diff, top1_equal,
              out.scores.rows);
  EXPECT_LT(max_diff, 1e-4);
  EXPECT_GE(top1_equal, 110u);
  ASSERT_TRUE(out.timing.encode_s_per_image && out.timing.match_s_per_pair && out.timing.match_s_per_pair_float64);
  std::printf("[ cohog ] t_e %.2f ms, t_m %.3f ms/pair (float64 %.3f ms), encode wall %.3f s, match wall %.3f s\n",
              *out.timing.encode_s_per_image * 1e3, *out.timing.match_s_per_pair * 1e3,
              *out.timing.match_s_per_pair_float64 * 1e3, *out.timing.encode_wall_s, *out.timing.match_wall_s);

  // AUC-PR under the vprbench protocol: 0.6924 for the original's matrix today.
  const MetricValue auc_pr = testing::vprbench_auc_pr(out, dataset);
  ASSERT_TRUE(auc_pr.value) << auc_pr.undefined_reason;
  std::printf("[ cohog ] AUC-PR (vprbench protocol) %.4f\n", *auc_pr.value);
  EXPECT_NEAR(*auc_pr.value, 0.6924, 0.002);

  // Reported, not asserted: the distance to the authors' own (older) matrix.
  testing::report_distance("cohog", out.scores,
                           *dataset_dir_root / "reference_outputs/vprbench_precomputed/corridor/CoHOG/similarity.npy");
}

}  // namespace
}  // namespace vprbench
