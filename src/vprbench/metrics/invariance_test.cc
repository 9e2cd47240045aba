// separate_curves on hand-made curves: every expected number below is worked by hand in the comments.
#include "vprbench/metrics/invariance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "vprbench/core/error.h"

namespace vprbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(InvarianceCurves, FlatOneVersusFlatZeroGivesAreaNAndShoelaceZero) {
  // Shoelace by hand for n = 3: the polygon is (0,1) (1,1) (2,1) (0,0) (1,0) (2,0), closed at (0,1).
  // Terms x_k y_{k+1} - x_{k+1} y_k:
  //   (0,1)->(1,1): 0*1 - 1*1 = -1     (1,1)->(2,1): 1*1 - 2*1 = -1     (2,1)->(0,0): 2*0 - 0*1 = 0
  //   (0,0)->(1,0): 0                  (1,0)->(2,0): 0                  (2,0)->(0,1): 2*1 - 0*0 = 2
  // Sum 0, so the area is |0| / 2 = 0, while the area between the curves is 1 + 1 + 1 = 3.
  const CurveSeparation three = separate_curves({1, 1, 1}, {0, 0, 0}, Protocol::kVprBench);
  EXPECT_EQ(three.area_between, 3.0);
  ASSERT_TRUE(three.shoelace.has_value());
  EXPECT_EQ(*three.shoelace, 0.0);
  EXPECT_EQ(three.margins, (std::vector<double>{1, 1, 1}));
  EXPECT_FALSE(three.limit.has_value());

  // Every n: area n (the paper's ideal), shoelace 0 (the same cancellation, the closing edge gives
  // (n-1)*1 against n-1 edges of -1).
  for (std::size_t n : {1u, 2u, 5u, 19u, 119u}) {
    const CurveSeparation flat =
        separate_curves(std::vector<double>(n, 1.0), std::vector<double>(n, 0.0), Protocol::kVprBench);
    EXPECT_EQ(flat.area_between, static_cast<double>(n)) << n;
    EXPECT_EQ(*flat.shoelace, 0.0) << n;
    EXPECT_FALSE(flat.limit.has_value()) << n;
  }
}

TEST(InvarianceCurves, ShoelaceOnlyUnderTheVprBenchProtocol) {
  EXPECT_FALSE(separate_curves({1, 1}, {0, 0}, Protocol::kStandard).shoelace.has_value());
  EXPECT_TRUE(separate_curves({1, 1}, {0, 0}, Protocol::kVprBench).shoelace.has_value());
}

TEST(InvarianceCurves, ShoelaceOfFallingCurvesIsNotTheAreaBetweenThem) {
  // same = 1, 0.5, 0.2; different = 0.1, 0.3, 0.2. Polygon (0,1) (1,.5) (2,.2) (0,.1) (1,.3) (2,.2):
  //   0*.5 - 1*1 = -1;  1*.2 - 2*.5 = -.8;  2*.1 - 0*.2 = .2;  0*.3 - 1*.1 = -.1;  1*.2 - 2*.3 = -.4;
  //   closing 2*1 - 0*.2 = 2.  Sum -0.1, area 0.05.  Area between: .9 + .2 + 0 = 1.1.
  // Margins against the highest different score 0.3: .7, .2, -.1, so the limit is step 2.
  const CurveSeparation s = separate_curves({1, 0.5, 0.2}, {0.1, 0.3, 0.2}, Protocol::kVprBench);
  EXPECT_NEAR(*s.shoelace, 0.05, 1e-12);
  EXPECT_NEAR(s.area_between, 1.1, 1e-12);
  ASSERT_EQ(s.margins.size(), 3u);
  EXPECT_NEAR(s.margins[0], 0.7, 1e-12);
  EXPECT_NEAR(s.margins[1], 0.2, 1e-12);
  EXPECT_NEAR(s.margins[2], -0.1, 1e-12);
  EXPECT_EQ(s.limit, 2u);
}

TEST(InvarianceCurves, LimitIsAgainstTheHighestDifferentPlaceScoreNotTheOneAtTheStep) {
  // same = 1, 0.8, 0.6, 0.2 falls; different = 0.1, 0.2, 0.3, 0.9 rises and crosses it only at step 3.
  // The highest different-place score is 0.9, so the margins are .1, -.1, -.3, -.7: from step 1 on, a
  // threshold that accepts place A's image would also accept a place-B image. Limit 1, not 3.
  // Area: .9 + .6 + .3 - .7 = 1.1.
  const CurveSeparation s = separate_curves({1, 0.8, 0.6, 0.2}, {0.1, 0.2, 0.3, 0.9}, Protocol::kStandard);
  EXPECT_EQ(s.limit, 1u);
  ASSERT_EQ(s.margins.size(), 4u);
  EXPECT_NEAR(s.margins[0], 0.1, 1e-12);
  EXPECT_NEAR(s.margins[1], -0.1, 1e-12);
  EXPECT_NEAR(s.margins[3], -0.7, 1e-12);
  EXPECT_NEAR(s.area_between, 1.1, 1e-12);

  // Crossing curves, the highest different score at the crossing: same = .9 .7 .4, different = .2 .5 .6:
  // margins .3, .1, -.2: limit 2, the step where the curves cross.
  EXPECT_EQ(separate_curves({0.9, 0.7, 0.4}, {0.2, 0.5, 0.6}, Protocol::kStandard).limit, 2u);
}

TEST(InvarianceCurves, EqualAtAStepIsTheLimit) {
  // Exact binary fractions, so that the margin is exactly 0: same = 1, .5, .25, highest different .5.
  const CurveSeparation s = separate_curves({1, 0.5, 0.25}, {0.5, 0, 0}, Protocol::kStandard);
  EXPECT_EQ(s.margins, (std::vector<double>{0.5, 0, -0.25}));
  EXPECT_EQ(s.limit, 1u);  // margin 0 <= 0
  // Equal at step 0: limit 0.
  EXPECT_EQ(separate_curves({0.5, 1}, {0.5, 0.5}, Protocol::kStandard).limit, 0u);
}

TEST(InvarianceCurves, NaNCannotSeparate) {
  // A NaN same-place score: its margin is NaN and counts as the limit; the area is NaN.
  const CurveSeparation same_nan = separate_curves({1, kNaN, 1}, {0, 0, 0}, Protocol::kVprBench);
  EXPECT_EQ(same_nan.limit, 1u);
  EXPECT_EQ(same_nan.margins[0], 1.0);
  EXPECT_TRUE(std::isnan(same_nan.margins[1]));
  EXPECT_EQ(same_nan.margins[2], 1.0);
  EXPECT_TRUE(std::isnan(same_nan.area_between));
  EXPECT_TRUE(std::isnan(*same_nan.shoelace));

  // A NaN different-place score: the highest different score is unknown, so every margin is NaN and the
  // limit is step 0, wherever the NaN is.
  const CurveSeparation different_nan = separate_curves({1, 1, 1}, {0, 0, kNaN}, Protocol::kStandard);
  EXPECT_EQ(different_nan.limit, 0u);
  for (const double m : different_nan.margins) EXPECT_TRUE(std::isnan(m));
  EXPECT_TRUE(std::isnan(different_nan.area_between));
}

TEST(InvarianceCurves, LengthMismatchAndEmptyCurvesThrow) {
  EXPECT_THROW(separate_curves({1, 1}, {0}, Protocol::kStandard), Error);
  EXPECT_THROW(separate_curves({}, {}, Protocol::kStandard), Error);
  EXPECT_THROW(separate_curves({1}, {}, Protocol::kVprBench), Error);
  try {
    separate_curves({1, 1}, {0}, Protocol::kStandard);
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "invariance curves: the same-place curve has 2 points but the different-place curve 1");
  }
}

}  // namespace
}  // namespace vprbench
