// The invariance analysis on real photographs: the generator's layout-json set made from shared/'s corridor
// dataset (default options), analysed with hog. What is asserted follows from the construction, not from
// printed values: every axis starts at the zero variation, whose same-place image is the keyframe itself
// (A/base.png), so its raw score is the keyframe's self-score and 1 on the common scale; and a yaw turn moves
// every HOG cell over different content, more the larger the turn, so over the first steps (0, 2, 4, 6 deg)
// HOG's same-place score falls step by step.
#include <gtest/gtest.h>

#include <cstdio>

#include "vprbench/analysis/invariance.h"
#include "vprbench/dataset/variations/make_variations.h"
#include "vprbench/dataset/variations/variation_layouts.h"
#include "vprbench/dataset/variations/variation_plan.h"
#include "vprbench/testing/create_as.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::analysis {
namespace {

TEST(InvarianceCorridor, HogOnTheGeneratedSetFollowsTheConstruction) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  vprbench::testing::TempDir dir;
  MakeVariationsOptions make;
  make.from = corridor;
  make.out = dir.path() / "corridor-variations";
  const MakeVariationsSummary made = make_variations(make);
  ASSERT_GT(made.images, 0u);

  const VariationSet set = load_variation_set(make.out);
  const auto technique = vprbench::testing::create_as<ImageTechnique>("hog");
  const results::InvarianceRun run =
      analyse_invariance(set, *technique, technique->name(), technique->spec(), InvarianceOptions{});
  ASSERT_GT(run.self_score, 0.0);
  ASSERT_EQ(run.axes.size(), standard_axis_names().size());

  for (const auto& axis : run.axes) {
    ASSERT_FALSE(axis.points.empty()) << axis.axis;
    const auto& zero = axis.points.front();
    EXPECT_EQ(zero.same_image, set.keyframe) << axis.axis;
    EXPECT_EQ(zero.same_raw, run.self_score) << axis.axis;
    EXPECT_DOUBLE_EQ(zero.same, 1.0) << axis.axis;
    EXPECT_EQ(axis.missing_images, 0u) << axis.axis;
  }

  const results::InvarianceAxisResult* yaw = run.find_axis("yaw");
  ASSERT_NE(yaw, nullptr);
  // The default yaw range is 0:30:2 degrees; the first four steps are 0, 2, 4 and 6 degrees.
  const AxisRange range = default_axis_range("yaw");
  ASSERT_GE(yaw->points.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(yaw->points[i].value, range.start + i * range.step);
  for (std::size_t i = 1; i < 4; ++i) {
    std::printf("hog yaw %+g deg: same %.4f\n", yaw->points[i].value, yaw->points[i].same);
    EXPECT_LT(yaw->points[i].same, yaw->points[i - 1].same)
        << "yaw step " << i << " (" << yaw->points[i].value << " deg)";
  }
}

}  // namespace
}  // namespace vprbench::analysis
