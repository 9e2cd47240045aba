// The plan of a generated set: axes, steps, file names and exact parameters, against the stated defaults
// and namings (docs/invariance.md, "Making a variation-quantified set").
#include "vprbench/dataset/variations/variation_plan.h"

#include <cmath>
#include <initializer_list>
#include <set>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"

namespace vprbench {
namespace {

const VariationAxis& axis_named(const VariationPlan& plan, const std::string& name) {
  for (const auto& axis : plan.axes)
    if (axis.name == name) return axis;
  throw std::runtime_error("no axis " + name);
}

TEST(VariationPlan, LayoutJsonHasEveryAxisStartingAtTheKeyframe) {
  const VariationPlan plan = plan_variations({});
  EXPECT_EQ(plan.keyframe, "A/base.png");
  const std::vector<std::string> expected = {
      "yaw", "pitch", "forward", "lateral", "exposure", "gamma", "light", "colour-temperature", "noise"};
  ASSERT_EQ(plan.axes.size(), expected.size());
  std::size_t steps = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& axis = plan.axes[i];
    EXPECT_EQ(axis.name, expected[i]);
    ASSERT_GE(axis.steps.size(), 2u);
    EXPECT_EQ(axis.steps[0].same_image, "A/base.png") << axis.name;
    EXPECT_EQ(axis.steps[0].different_image, "B/base.png") << axis.name;
    steps += axis.steps.size() - 1;
  }
  // yaw 0..30 step 2: 16 steps; gamma 1..3 step 0.25: 9; noise: none then 40..10 dB step 5: 8.
  EXPECT_EQ(axis_named(plan, "yaw").steps.size(), 16u);
  EXPECT_EQ(axis_named(plan, "yaw").steps[15].value, 30);
  EXPECT_EQ(axis_named(plan, "gamma").steps.size(), 9u);
  EXPECT_EQ(axis_named(plan, "gamma").steps[0].value, 1);
  EXPECT_EQ(axis_named(plan, "lateral").steps[3].value, 0.6);  // rounded: not 0.6000000000000001
  const auto& noise = axis_named(plan, "noise");
  ASSERT_EQ(noise.steps.size(), 8u);
  EXPECT_EQ(noise.steps[0].value, 0);
  EXPECT_NEAR(noise.steps[5].value, 0.1, 1e-9);  // 20 dB: noise RMS a tenth of the signal's
  EXPECT_EQ(noise.steps[1].label, "snr40dB");
  // Every step but the zeros is one image of A and one of B, plus the two photographs.
  EXPECT_EQ(plan.images.size(), 2 * (steps + 1));
  std::set<std::string> files;
  for (const auto& image : plan.images) EXPECT_TRUE(files.insert(image.file).second) << image.file;
  EXPECT_EQ(plan.images.front().file, "A/base.png");
  EXPECT_TRUE(plan.images.front().variation.is_identity());
}

TEST(VariationPlan, StepsCarryTheirExactParameters) {
  const VariationPlan plan = plan_variations({});
  for (const auto& image : plan.images) {
    if (image.file == "A/yaw_03.png") {
      EXPECT_EQ(image.variation.pose.yaw_deg, 6);
    }
    if (image.file == "B/forward_02.png") {
      EXPECT_EQ(image.variation.pose.forward_m, 1);
    }
    if (image.file == "A/exposure_01.png") {
      EXPECT_EQ(image.variation.ev, -0.5);
    }
    if (image.file == "A/light_02.png") {
      ASSERT_TRUE(image.variation.light);
      EXPECT_EQ(image.variation.light->azimuth_deg, 180);
      EXPECT_EQ(image.variation.light->elevation_deg, 70);  // 20 degrees from the camera's direction
    }
    if (image.file == "A/colour-temperature_01.png") {
      EXPECT_EQ(image.variation.kelvin, 6000);
    }
    if (image.file == "A/noise_01.png") {
      EXPECT_EQ(image.variation.snr_db.value_or(0), 40);
    }
  }
}

TEST(VariationPlan, RangesAndAxesCanBeChosen) {
  VariationPlanOptions options;
  options.axes = {"lateral", "yaw"};
  options.ranges["yaw"] = parse_axis_range("0:10:5", "--range yaw");
  options.ranges["lateral"] = parse_axis_range("0.5:1:0.5", "--range lateral");  // no zero: prepended
  const VariationPlan plan = plan_variations(options);
  ASSERT_EQ(plan.axes.size(), 2u);
  EXPECT_EQ(plan.axes[0].name, "lateral");
  ASSERT_EQ(plan.axes[0].steps.size(), 3u);
  EXPECT_EQ(plan.axes[0].steps[0].value, 0);
  EXPECT_EQ(plan.axes[0].steps[1].value, 0.5);
  EXPECT_EQ(plan.axes[1].steps.size(), 3u);
  EXPECT_EQ(plan.images.size(), 2u * (1 + 2 + 2));

  options.ranges["yaw"] = parse_axis_range("0:10:-5", "--range yaw");
  EXPECT_THROW(plan_variations(options), Error);
  options.ranges["yaw"] = parse_axis_range("0:10:0", "--range yaw");
  EXPECT_THROW(plan_variations(options), Error);
  options.ranges.clear();
  options.axes = {"roll"};
  EXPECT_THROW(plan_variations(options), Error);
  options.axes = {"yaw", "yaw"};
  EXPECT_THROW(plan_variations(options), Error);
  EXPECT_THROW(parse_axis_range("0:10", "--range yaw"), Error);
  EXPECT_THROW(parse_axis_range("0:10:1x", "--range yaw"), Error);
}

TEST(VariationPlan, PointFeaturesWritesTheAxesImagesOrTheFullGrid) {
  VariationPlanOptions options;
  options.naming = VariationNaming::kPointFeatures;
  const VariationPlan plan = plan_variations(options);
  EXPECT_EQ(plan.keyframe, "SET001/Img001_01.bmp");
  EXPECT_EQ(plan.images.size(), 2u * (119 + 18));
  ASSERT_EQ(plan.axes.size(), 2u);
  EXPECT_EQ(plan.axes[0].name, "viewpoint");
  EXPECT_EQ(plan.axes[0].steps.size(), 119u);
  EXPECT_EQ(plan.axes[0].steps[11].same_image, "SET001/Img012_01.bmp");
  EXPECT_EQ(plan.axes[0].steps[11].different_image, "SET002/Img012_01.bmp");
  EXPECT_EQ(plan.axes[1].steps.size(), 19u);
  EXPECT_EQ(plan.axes[1].steps[18].same_image, "SET001/Img001_19.bmp");
  options.full_grid = true;
  const VariationPlan grid = plan_variations(options);
  EXPECT_EQ(grid.images.size(), 2u * 119 * 19);
  std::set<std::string> files;
  for (const auto& image : grid.images) files.insert(image.file);
  EXPECT_EQ(files.size(), grid.images.size());
  EXPECT_TRUE(files.count("SET002/Img119_19.bmp"));
}

TEST(VariationPlan, PointFeaturesPositionsLieOnThreeArcs) {
  const double d = 20;
  EXPECT_TRUE(pointfeatures_pose(1, d).is_identity());
  // Arc 1 (1..49) turns 40 degrees at radius d; arc 2 (50..94) 25 degrees at 1.3 d; arc 3 (95..119) 20
  // degrees at 1.6 d, all about the same middle direction (20 degrees).
  EXPECT_NEAR(pointfeatures_pose(49, d).yaw_deg, 40, 1e-9);
  EXPECT_NEAR(pointfeatures_pose(50, d).yaw_deg, 7.5, 1e-9);
  EXPECT_NEAR(pointfeatures_pose(94, d).yaw_deg, 32.5, 1e-9);
  EXPECT_NEAR(pointfeatures_pose(95, d).yaw_deg, 10, 1e-9);
  EXPECT_NEAR(pointfeatures_pose(119, d).yaw_deg, 30, 1e-9);
  for (const auto& [position, radius] :
       std::initializer_list<std::pair<int, double>>{{25, 1.0}, {70, 1.3}, {110, 1.6}}) {
    const CameraPose pose = pointfeatures_pose(position, d);
    EXPECT_NEAR(std::hypot(pose.lateral_m, d - pose.forward_m), radius * d, 1e-9) << position;
  }
  EXPECT_FALSE(pointfeatures_light(1));
  ASSERT_TRUE(pointfeatures_light(19));
  EXPECT_EQ(pointfeatures_light(19)->azimuth_deg, 97);
  EXPECT_EQ(pointfeatures_light(19)->elevation_deg, 56);
  EXPECT_THROW(pointfeatures_pose(120, d), Error);
}

TEST(VariationPlan, QutMultilaneIsFiveLanesByThreeForwardSteps) {
  VariationPlanOptions options;
  options.naming = VariationNaming::kQutMultilane;
  const VariationPlan plan = plan_variations(options);
  EXPECT_EQ(plan.keyframe, "Place1/0.jpg");
  ASSERT_EQ(plan.images.size(), 30u);
  const PlannedImage& seven = plan.images[7];
  EXPECT_EQ(seven.file, "Place1/7.jpg");
  EXPECT_EQ(seven.variation.pose.forward_m, 3.5);           // 7 / 5 = 1 forward step
  EXPECT_NEAR(seven.variation.pose.lateral_m, 2.4, 1e-12);  // 7 % 5 = 2 lanes
  EXPECT_EQ(plan.images[15 + 14].file, "Place2/14.jpg");
  EXPECT_TRUE(plan.images[0].variation.is_identity());
}

TEST(VariationPlan, MitMultiIllumHas25LightDirections) {
  VariationPlanOptions options;
  options.naming = VariationNaming::kMitMultiIllum;
  const VariationPlan plan = plan_variations(options);
  EXPECT_EQ(plan.keyframe, "room1/dir_0_mip2.jpg");
  ASSERT_EQ(plan.images.size(), 50u);
  EXPECT_EQ(plan.images[24].file, "room1/dir_24_mip2.jpg");
  EXPECT_EQ(plan.images[25].file, "room2/dir_0_mip2.jpg");
  EXPECT_FALSE(plan.images[0].variation.light);
  std::set<std::pair<double, double>> directions;
  for (int k = 1; k < 25; ++k)
    directions.insert({plan.images[k].variation.light->azimuth_deg, plan.images[k].variation.light->elevation_deg});
  EXPECT_EQ(directions.size(), 24u);
}

TEST(VariationPlan, FixedNamingsRefuseAxisOptions) {
  VariationPlanOptions options;
  options.naming = VariationNaming::kQutMultilane;
  options.axes = {"yaw"};
  EXPECT_THROW(plan_variations(options), Error);
  options.axes.clear();
  options.full_grid = true;
  EXPECT_THROW(plan_variations(options), Error);
  EXPECT_THROW(parse_variation_naming("dtu"), Error);
  EXPECT_EQ(parse_variation_naming("mit-multiillum"), VariationNaming::kMitMultiIllum);
}

}  // namespace
}  // namespace vprbench
