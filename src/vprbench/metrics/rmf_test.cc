// RMF / TMF on hand-worked strides. Timings are powers of two so the strides are exact.
#include "vprbench/metrics/rmf.h"

#include <gtest/gtest.h>

namespace vprbench::metrics_detail {
namespace {

const std::vector<bool> kCorrect{true, false, true, true, false, true, true, true, false, true};  // 7 correct

TechniqueTiming timing(double te, double tm) {
  TechniqueTiming t;
  t.encode_s_per_image = te;
  t.match_s_per_pair = tm;
  return t;
}

TEST(Rmf, VprBenchUsesQueryCountAndTruncates) {
  // t_e + t_m Q = 0.125 + 10 / 128 = 0.203125 s; 10 fps in / 4.92 fps = 2.03 -> k = 2.
  // Frames 0 and (i + 1) % 2 == 0: 0, 1, 3, 5, 7, 9 -> correct at 0, 3, 5, 7, 9.
  const RmfSummary s = compute_rmf(kCorrect, 1000, timing(0.125, 1.0 / 128), 10.0, Protocol::kVprBench);
  EXPECT_EQ(s.stride, 2u);
  EXPECT_EQ(s.rmf.value, 5.0);
  EXPECT_EQ(s.tmf.value, 7.0);
}

TEST(Rmf, StandardUsesMapSizeAndRoundsUp) {
  // R = 10: 10 fps x 0.203125 s = 2.03 frames busy -> k = 3: frames 0, 3, 6, 9, all correct.
  const RmfSummary ten = compute_rmf(kCorrect, 10, timing(0.125, 1.0 / 128), 10.0, Protocol::kStandard);
  EXPECT_EQ(ten.stride, 3u);
  EXPECT_EQ(ten.rmf.value, 4.0);
  // R = 8: 10 x (0.125 + 0.0625) = 1.875 -> k = 2: frames 0, 2, 4, 6, 8 -> correct at 0, 2, 6.
  const RmfSummary eight = compute_rmf(kCorrect, 8, timing(0.125, 1.0 / 128), 10.0, Protocol::kStandard);
  EXPECT_EQ(eight.stride, 2u);
  EXPECT_EQ(eight.rmf.value, 3.0);
}

TEST(Rmf, FastTechniqueKeepsEveryFrame) {
  const RmfSummary s = compute_rmf(kCorrect, 10, timing(0.001, 0.0), 10.0, Protocol::kStandard);
  EXPECT_EQ(s.stride, 1u);
  EXPECT_EQ(s.rmf.value, 7.0);
}

TEST(Rmf, VerySlowTechniqueOnlyTakesTheFirstFrame) {
  const RmfSummary s = compute_rmf(kCorrect, 10, timing(1e300, 0.0), 10.0, Protocol::kVprBench);
  EXPECT_EQ(s.rmf.value, 1.0);
}

TEST(Rmf, UndefinedWithoutTiming) {
  TechniqueTiming no_match;
  no_match.encode_s_per_image = 0.1;
  EXPECT_FALSE(compute_rmf(kCorrect, 10, {}, 10.0, Protocol::kStandard).rmf.value);
  const RmfSummary s = compute_rmf(kCorrect, 10, no_match, 10.0, Protocol::kStandard);
  EXPECT_FALSE(s.rmf.value);
  EXPECT_NE(s.rmf.undefined_reason.find("t_m"), std::string::npos);
  EXPECT_EQ(s.tmf.value, 7.0);  // TMF needs no timing
  EXPECT_FALSE(compute_rmf(kCorrect, 10, timing(0, 0), 10.0, Protocol::kVprBench).rmf.value);
  EXPECT_FALSE(compute_rmf(kCorrect, 10, timing(-1, 0), 10.0, Protocol::kStandard).rmf.value);
}

}  // namespace
}  // namespace vprbench::metrics_detail
