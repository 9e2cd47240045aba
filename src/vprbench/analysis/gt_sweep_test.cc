#include "vprbench/analysis/gt_sweep.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "vprbench/testing/test_support.h"

namespace vprbench::analysis {
namespace {

using testing::error_of;

GroundTruth gt_of(std::vector<std::vector<int>> refs) { return GroundTruth{std::move(refs)}; }

// 6 x 6 scores: query q's best ref is kGtSweepTop1[q] (score 1), every other score 0 (ties go to the lower index).
// Its distances |top1 - q| are 0, 1, 2, 2, 3, 0, so on the diagonal R@1 is 2/6 at k = 0, 3/6 at k = 1, 5/6 at
// k = 2 and 6/6 from k = 3 on.
constexpr int kGtSweepTop1[6] = {0, 2, 0, 5, 1, 5};

ScoreMatrix hand_scores() {
  ScoreMatrix s(6, 6);
  for (int q = 0; q < 6; ++q) s.at(q, kGtSweepTop1[q]) = 1.0;
  return s;
}

GtSweepSettings settings_of(GtCentre centre, std::vector<int> tolerances) {
  GtSweepSettings s;
  s.centre = centre;
  s.tolerances = std::move(tolerances);
  return s;
}

TEST(GtSweepTolerances, RangesAndListsInTheOrderGiven) {
  EXPECT_EQ(parse_tolerances("0..5"), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(parse_tolerances("3"), (std::vector<int>{3}));
  EXPECT_EQ(parse_tolerances("0,2,4"), (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(parse_tolerances("0..2, 5,10..11"), (std::vector<int>{0, 1, 2, 5, 10, 11}));
  EXPECT_EQ(parse_tolerances("4,1"), (std::vector<int>{4, 1}));
}

TEST(GtSweepTolerances, BadListsSayWhy) {
  EXPECT_NE(error_of([] { parse_tolerances("5..2"); }).find("starts after it ends"), std::string::npos);
  EXPECT_NE(error_of([] { parse_tolerances(""); }).find("no tolerance given"), std::string::npos);
  EXPECT_NE(error_of([] { parse_tolerances("a"); }).find("'a' is not a whole number"), std::string::npos);
  EXPECT_NE(error_of([] { parse_tolerances("1.5"); }).find("not a whole number"), std::string::npos);
  EXPECT_NE(error_of([] { parse_tolerances("-1"); }).find("out of range"), std::string::npos);
  EXPECT_NE(error_of([] { parse_tolerances("0.."); }).find("not a whole number"), std::string::npos);
  EXPECT_NE(error_of([] { parse_tolerances("1,,2"); }).find("empty item"), std::string::npos);
  EXPECT_NE(error_of([] { parse_tolerances("0..3,2"); }).find("2 is listed twice"), std::string::npos);
  EXPECT_NE(error_of([] { parse_tolerances("0..5000"); }).find("more than 1000"), std::string::npos);
  EXPECT_EQ(error_of([] { parse_tolerances("x"); }).rfind("--tolerance 'x': ", 0), 0u);
}

TEST(GtSweepCentre, NamesBothChoices) {
  EXPECT_EQ(parse_gt_centre("diagonal"), GtCentre::kDiagonal);
  EXPECT_EQ(parse_gt_centre("given"), GtCentre::kGiven);
  const std::string e = error_of([] { parse_gt_centre("middle"); });
  EXPECT_NE(e.find("--centre 'middle'"), std::string::npos);
  EXPECT_NE(e.find("diagonal"), std::string::npos);
  EXPECT_NE(e.find("given"), std::string::npos);
}

TEST(GtSweepGroundTruth, DiagonalClipsAtTheEnds) {
  EXPECT_EQ(diagonal_ground_truth(6, 6, 0).refs, (std::vector<std::vector<int>>{{0}, {1}, {2}, {3}, {4}, {5}}));
  EXPECT_EQ(diagonal_ground_truth(6, 6, 1).refs,
            (std::vector<std::vector<int>>{{0, 1}, {0, 1, 2}, {1, 2, 3}, {2, 3, 4}, {3, 4, 5}, {4, 5}}));
  EXPECT_EQ(diagonal_ground_truth(3, 3, 5).refs, (std::vector<std::vector<int>>{{0, 1, 2}, {0, 1, 2}, {0, 1, 2}}));
}

TEST(GtSweepGroundTruth, WidenedMergesOverlapsAndKeepsTrueNegatives) {
  const GroundTruth given = gt_of({{2}, {}, {0, 3}, {5}});
  EXPECT_EQ(widened_ground_truth(given, 6, 0).refs, given.refs);
  EXPECT_EQ(widened_ground_truth(given, 6, 1).refs,
            (std::vector<std::vector<int>>{{1, 2, 3}, {}, {0, 1, 2, 3, 4}, {4, 5}}));
  EXPECT_EQ(widened_ground_truth(given, 6, 2).refs,
            (std::vector<std::vector<int>>{{0, 1, 2, 3, 4}, {}, {0, 1, 2, 3, 4, 5}, {3, 4, 5}}));
}

TEST(GtSweepGroundTruth, GivenCentreOnTheIdentityIsTheDiagonal) {
  const GroundTruth identity = diagonal_ground_truth(6, 6, 0);
  for (int k = 0; k <= 6; ++k)
    EXPECT_EQ(widened_ground_truth(identity, 6, k).refs, diagonal_ground_truth(6, 6, k).refs) << "k = " << k;
}

TEST(GtSweepGroundTruth, InvertedHandCase) {
  // 3 queries over 4 refs: ref 0 and 3 are in no set (true negatives once swapped).
  const GroundTruth given = gt_of({{1}, {1, 2}, {}});
  EXPECT_EQ(inverted_ground_truth(given, 4).refs, (std::vector<std::vector<int>>{{}, {0, 1}, {1}, {}}));
  // Inverting twice gives the sets back.
  EXPECT_EQ(inverted_ground_truth(inverted_ground_truth(given, 4), 3).refs, given.refs);
}

TEST(GtSweepGroundTruth, TransposedScores) {
  ScoreMatrix s(2, 3);
  for (std::size_t i = 0; i < 6; ++i) s.values[i] = static_cast<double>(i);
  const ScoreMatrix t = transposed_scores(s);
  ASSERT_EQ(t.rows, 3u);
  ASSERT_EQ(t.cols, 2u);
  EXPECT_EQ(t.values, (std::vector<double>{0, 3, 1, 4, 2, 5}));
}

TEST(GtSweepGroundTruth, DiagonalNeedsAsManyQueriesAsRefs) {
  const std::string e = error_of([] { sweep_ground_truth(gt_of({{0}, {1}}), 3, GtCentre::kDiagonal, 0); });
  EXPECT_NE(e.find("2 queries but 3 references"), std::string::npos);
  EXPECT_NE(e.find("--centre given"), std::string::npos);
  EXPECT_EQ(sweep_ground_truth(gt_of({{0}, {1}}), 3, GtCentre::kGiven, 1).refs,
            (std::vector<std::vector<int>>{{0, 1}, {0, 1, 2}}));
  // The given level never needs the diagonal.
  EXPECT_EQ(sweep_ground_truth(gt_of({{0}, {1}}), 3, GtCentre::kDiagonal, std::nullopt).refs,
            (std::vector<std::vector<int>>{{0}, {1}}));
}

TEST(GtSweepHandCase, RecallAtOneOnTheDiagonal) {
  const ScoreMatrix scores = hand_scores();
  const auto o = sweep_orientation("original", {{"T", &scores, {}}}, diagonal_ground_truth(6, 6, 0), 6,
                                   settings_of(GtCentre::kDiagonal, {0, 1, 2, 3, 4, 5}));
  ASSERT_EQ(o.levels.size(), 7u);
  EXPECT_FALSE(o.levels[0].tolerance);
  const double expected[] = {2.0 / 6, 2.0 / 6, 3.0 / 6, 5.0 / 6, 1, 1, 1};  // given (= k 0), then k = 0..5
  for (std::size_t i = 0; i < 7; ++i) {
    ASSERT_TRUE(o.levels[i].scores[0].values.at(1).value) << i;
    EXPECT_NEAR(*o.levels[i].scores[0].values.at(1).value, expected[i], 1e-12) << "level " << i;
  }
  EXPECT_EQ(o.levels[1].gt_pairs, 6u);
  EXPECT_EQ(o.levels[2].gt_pairs, 16u);  // 2 + 3 + 3 + 3 + 3 + 2
  EXPECT_EQ(o.levels[2].true_negatives, 0u);
}

TEST(GtSweepHandCase, SwappedRecallAtOne) {
  // Swapped, ref r is the query: its best "ref" is the first query whose row has 1 in column r, else query 0
  // (all 0: the lower index wins): r 0 -> 0, 1 -> 4, 2 -> 1, 3 -> 0, 4 -> 0, 5 -> 3; distances 0, 3, 1, 3, 4, 2.
  const ScoreMatrix swapped = transposed_scores(hand_scores());
  const GroundTruth inverted = inverted_ground_truth(diagonal_ground_truth(6, 6, 0), 6);
  const auto o = sweep_orientation("swapped", {{"T", &swapped, {}}}, inverted, 6,
                                   settings_of(GtCentre::kDiagonal, {0, 1, 2, 3, 4}));
  const double expected[] = {1.0 / 6, 1.0 / 6, 2.0 / 6, 3.0 / 6, 5.0 / 6, 1};
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_NEAR(*o.levels[i].scores[0].values.at(1).value, expected[i], 1e-12) << "level " << i;
}

TEST(GtSweepHandCase, GivenCentreWidensTheDatasetsSets) {
  // Given sets far from the diagonal: query q's place is ref 5 - q. Top-1 refs 0, 2, 0, 5, 1, 5 sit at distances
  // 5, 2, 3, 3, 0, 5 from it: R@1 1/6 at k = 0, 2/6 at k = 2, 4/6 at k = 3, 1 at k = 5.
  const ScoreMatrix scores = hand_scores();
  const GroundTruth given = gt_of({{5}, {4}, {3}, {2}, {1}, {0}});
  const auto o =
      sweep_orientation("original", {{"T", &scores, {}}}, given, 6, settings_of(GtCentre::kGiven, {0, 2, 3, 5}));
  const double expected[] = {1.0 / 6, 1.0 / 6, 2.0 / 6, 4.0 / 6, 1};
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_NEAR(*o.levels[i].scores[0].values.at(1).value, expected[i], 1e-12) << "level " << i;
}

TEST(GtSweepHandCase, ScoresOfTheWrongSizeAreRefused) {
  const ScoreMatrix scores(6, 5);
  const std::string e = error_of([&] {
    sweep_orientation("original", {{"T", &scores, {}}}, diagonal_ground_truth(6, 6, 0), 6,
                      settings_of(GtCentre::kGiven, {0}));
  });
  EXPECT_NE(e.find("'T' has 6 x 5 scores"), std::string::npos);
}

// An orientation with AUC-PR values only, for the stability's hand cases.
const results::MetricRef kAucPr = results::MetricRef::of(results::MetricId::kAucPr);

results::GtSweepOrientation orientation_of(const std::vector<std::vector<std::optional<double>>>& auc) {
  results::GtSweepOrientation o;
  for (std::size_t i = 0; i < auc.size(); ++i) {
    results::GtSweepLevel level;
    if (i) level.tolerance = static_cast<int>(i - 1);
    for (const auto& v : auc[i]) {
      results::GtSweepScores s;
      s.values = {v ? MetricValue::of(*v) : MetricValue::undefined("no positives")};  // AUC-PR only, ranked by
      level.scores.push_back(s);
    }
    o.levels.push_back(std::move(level));
  }
  return o;
}

TEST(GtSweepStability, KendallTauAndTopTechniqueByHand) {
  // given A > B > C; k 0 the same order; k 1 reversed; k 2 A = B > C; k 3 all tied.
  auto o = orientation_of({{0.9, 0.5, 0.1}, {0.8, 0.6, 0.2}, {0.3, 0.6, 0.7}, {0.6, 0.6, 0.1}, {0.5, 0.5, 0.5}});
  fill_rank_stability(o, {"A", "B", "C"}, 0, kAucPr);
  const auto& L = o.levels;
  EXPECT_DOUBLE_EQ(*L[0].stability.tau_b.value, 1.0);
  EXPECT_DOUBLE_EQ(*L[1].stability.tau_b.value, 1.0);
  EXPECT_DOUBLE_EQ(*L[2].stability.tau_b.value, -1.0);
  // Pairs (A,B) tied in y, (A,C) and (B,C) concordant: (2 - 0) / sqrt(3 * (3 - 1)).
  EXPECT_NEAR(*L[3].stability.tau_b.value, 2 / std::sqrt(6.0), 1e-12);
  EXPECT_FALSE(L[4].stability.tau_b.value);
  EXPECT_NE(L[4].stability.tau_b.undefined_reason.find("same AUC-PR at tolerance 3"), std::string::npos);

  EXPECT_EQ(L[0].stability.top, (std::vector<std::string>{"A"}));
  EXPECT_EQ(L[1].stability.top, (std::vector<std::string>{"A"}));
  EXPECT_EQ(L[2].stability.top, (std::vector<std::string>{"C"}));
  EXPECT_EQ(L[3].stability.top, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(L[4].stability.top, (std::vector<std::string>{"A", "B", "C"}));
  const bool vs_given[] = {false, false, true, true, true};
  // Undefined for the given ground truth and the first tolerance: neither has a tolerance before it.
  const std::optional<bool> vs_previous[] = {std::nullopt, std::nullopt, true, true, true};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(L[i].stability.top_changed_vs_given, vs_given[i]) << i;
    EXPECT_EQ(L[i].stability.top_changed_vs_previous, vs_previous[i]) << i;
  }
}

TEST(GtSweepStability, ChangesBackAreSeenAgainstThePreviousTolerance) {
  auto o = orientation_of({{0.9, 0.5}, {0.9, 0.5}, {0.4, 0.5}, {0.6, 0.5}});
  fill_rank_stability(o, {"A", "B"}, 0, kAucPr);
  EXPECT_EQ(o.levels[1].stability.top_changed_vs_previous, std::nullopt);  // the first tolerance has no previous
  EXPECT_EQ(o.levels[2].stability.top_changed_vs_previous, true);
  EXPECT_EQ(o.levels[3].stability.top_changed_vs_previous, true);
  EXPECT_FALSE(o.levels[3].stability.top_changed_vs_given);
}

TEST(GtSweepStability, UndefinedTauSaysWhy) {
  auto one = orientation_of({{0.9}, {0.8}});
  fill_rank_stability(one, {"A"}, 0, kAucPr);
  EXPECT_FALSE(one.levels[1].stability.tau_b.value);
  EXPECT_NE(one.levels[1].stability.tau_b.undefined_reason.find("fewer than 2 techniques"), std::string::npos);
  EXPECT_EQ(one.levels[1].stability.top, (std::vector<std::string>{"A"}));

  auto missing = orientation_of({{0.9, 0.5}, {std::nullopt, 0.4}});
  fill_rank_stability(missing, {"A", "B"}, 0, kAucPr);
  EXPECT_NE(missing.levels[1].stability.tau_b.undefined_reason.find("AUC-PR undefined for A at tolerance 0"),
            std::string::npos);
  EXPECT_EQ(missing.levels[1].stability.top, (std::vector<std::string>{"B"}));

  auto tied_given = orientation_of({{0.5, 0.5}, {0.9, 0.4}});
  fill_rank_stability(tied_given, {"A", "B"}, 0, kAucPr);
  EXPECT_NE(tied_given.levels[1].stability.tau_b.undefined_reason.find("at the given ground truth"), std::string::npos);
}

// Soft refs (a dataset's --soft-radius / --soft-tolerance) count neither way at every level. On the hand scores,
// with positives q and soft refs q-2..q+2 (but q): q1's top ref 2 and q2's top ref 0 are soft, so the next refs
// (all tied at 0, lower index first) are their own places, hits; q3's top ref 5 is soft, but its next, ref 0, is a
// miss; q4's top ref 1 is 3 away, not soft: a miss. R@1 = 4/6 (2/6 without the soft refs). At k = 1 the soft
// refs that became positives stop being soft (q0 keeps only ref 2), and R@1 is again 4/6 (3/6 without).
TEST(GtSweepSoft, SoftRefsCountNeitherWayAtEveryLevel) {
  GroundTruth given = diagonal_ground_truth(6, 6, 0);
  given.soft_refs.resize(6);
  for (int q = 0; q < 6; ++q)
    for (int r = std::max(0, q - 2); r <= std::min(5, q + 2); ++r)
      if (r != q) given.soft_refs[q].push_back(r);
  EXPECT_EQ(sweep_ground_truth(given, 6, GtCentre::kDiagonal, 1).soft_refs[0], (std::vector<int>{2}));
  EXPECT_EQ(sweep_ground_truth(given, 6, GtCentre::kGiven, 1).soft_refs[3], (std::vector<int>{1, 5}));
  const ScoreMatrix scores = hand_scores();
  const auto o = sweep_orientation("original", {{"T", &scores, {}}}, given, 6, settings_of(GtCentre::kDiagonal, {1}));
  ASSERT_EQ(o.levels.size(), 2u);
  for (const auto& level : o.levels) {
    ASSERT_EQ(level.scores.size(), 1u);
    ASSERT_TRUE(level.scores[0].values.at(1).value) << level.scores[0].values.at(1).undefined_reason;
    EXPECT_NEAR(*level.scores[0].values.at(1).value, 4.0 / 6, 1e-12) << level.tolerance_text();
  }
  // The swap keeps them: the soft pairs of this hand case are symmetric.
  EXPECT_EQ(inverted_ground_truth(given, 6).soft_refs, given.soft_refs);
}

}  // namespace
}  // namespace vprbench::analysis
