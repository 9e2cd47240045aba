// compute_metrics on hand-worked cases: every expected figure below was worked out by hand (the working
// is in the comments), not taken from the code.
#include "vprbench/metrics/metrics.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"

namespace vprbench {
namespace {

constexpr double kEps = 1e-12;

enum class Kind { kCorrect, kWrong, kNewPlace };

struct Q {
  double score;
  Kind kind;
  std::size_t gt_rank = 1;  // rank of the ground-truth ref when the top-1 is wrong
};

// R = 4 refs. A query with a match has ground truth {0}; a correct one retrieves 0, a wrong one 1. A new
// place (true negative) has no ground truth and retrieves 2.
struct Case {
  std::vector<QueryRanking> rankings;
  GroundTruth gt;
  static constexpr std::size_t kRefs = 4;
  explicit Case(const std::vector<Q>& queries) {
    for (const Q& q : queries) {
      QueryRanking r;
      r.top1_score = q.score;
      if (q.kind == Kind::kNewPlace) {
        r.top1_ref = 2;
        gt.refs.push_back({});
      } else {
        r.top1_ref = q.kind == Kind::kCorrect ? 0 : 1;
        r.gt_ranks = {q.kind == Kind::kCorrect ? 0 : q.gt_rank};
        gt.refs.push_back({0});
      }
      rankings.push_back(r);
    }
  }
  Metrics run(Protocol protocol, TechniqueTiming timing = {}, std::vector<int> recall_at = {}) const {
    MetricsOptions options;
    options.protocol = protocol;
    options.recall_at = std::move(recall_at);
    return compute_metrics(rankings, gt, kRefs, timing, options);
  }
};

double value(const MetricValue& m) {
  EXPECT_TRUE(m.value.has_value()) << "undefined: " << m.undefined_reason;
  return m.value.value_or(std::nan(""));
}

void expect_undefined(const MetricValue& m, const std::string& reason_part) {
  EXPECT_FALSE(m.value.has_value()) << "value " << m.value.value_or(0);
  EXPECT_NE(m.undefined_reason.find(reason_part), std::string::npos) << m.undefined_reason;
}

// Case A: five queries with a tie at 0.8 between a wrong and a correct query; no true negatives.
//   thresholds 0.9 (TP 1, FP 0), 0.8 (2, 1), 0.5 (3, 1), 0.3 (3, 2); sum(m) = 3.
const Case kCaseA(
    {{0.9, Kind::kCorrect}, {0.8, Kind::kWrong}, {0.8, Kind::kCorrect}, {0.5, Kind::kCorrect}, {0.3, Kind::kWrong}});

TEST(MetricsVprBench, TiesGroupedPrCurveAndArea) {
  const Metrics m = kCaseA.run(Protocol::kVprBench);
  // sklearn layout: increasing thresholds, then (recall 0, precision 1).
  EXPECT_EQ(m.pr.thresholds, (std::vector<double>{0.3, 0.5, 0.8, 0.9}));
  ASSERT_EQ(m.pr.x.size(), 5u);
  const std::vector<double> recall{1, 1, 2.0 / 3, 1.0 / 3, 0}, precision{0.6, 0.75, 2.0 / 3, 1, 1};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(m.pr.x[i], recall[i], kEps) << i;
    EXPECT_NEAR(m.pr.y[i], precision[i], kEps) << i;
  }
  // Trapezoids: 0 + 1/3 (3/4 + 2/3) / 2 + 1/3 (2/3 + 1) / 2 + 1/3 (1 + 1) / 2 = 17/72 + 20/72 + 24/72.
  EXPECT_NEAR(value(m.auc_pr), 61.0 / 72, kEps);
  // P0 = 1, largest recall at precision 1 = 1/3.
  EXPECT_NEAR(value(m.extended_precision), (1 + 1.0 / 3) / 2, kEps);
  EXPECT_NEAR(value(m.recall_at_100_precision), 1.0 / 3, kEps);
  EXPECT_NEAR(value(m.recall_at_95_precision), 1.0 / 3, kEps);
  // F1 at (P 3/4, R 1) = 6/7 is the best point.
  EXPECT_NEAR(value(m.f1_max), 6.0 / 7, kEps);
  EXPECT_NEAR(value(m.accuracy), 3.0 / 5, kEps);
}

TEST(MetricsVprBench, RocNegativesAreAllWrongQueries) {
  const Metrics m = kCaseA.run(Protocol::kVprBench);
  // Mann-Whitney over 3 x 2 pairs: 0.9 beats both, 0.8 ties one and beats one, 0.5 beats one: 4.5 / 6.
  EXPECT_NEAR(value(m.auc_roc), 0.75, kEps);
  ASSERT_EQ(m.roc.x.size(), 5u);
  EXPECT_DOUBLE_EQ(m.roc.thresholds.front(), 1.9);  // sklearn: highest threshold + 1
  EXPECT_EQ(m.roc.x, (std::vector<double>{0, 0, 0.5, 0.5, 1}));
}

// Case B: true negatives present. Has-match queries: q0, q2, q3, q4 (P = 4); q3 is wrong with its ground
// truth at rank 2; q1 and q5 are new places.
const Case kCaseB({{0.9, Kind::kCorrect},
                   {0.8, Kind::kNewPlace},
                   {0.8, Kind::kCorrect},
                   {0.6, Kind::kWrong, 2},
                   {0.5, Kind::kCorrect},
                   {0.2, Kind::kNewPlace}});

TEST(MetricsStandard, RecallOverQueriesWithAMatch) {
  const Metrics m = kCaseB.run(Protocol::kStandard);
  // thresholds 0.9 (1, 0), 0.8 (2, 1), 0.6 (2, 2), 0.5 (3, 2), 0.2 (3, 3); recall = TP / 4.
  EXPECT_EQ(m.pr.thresholds, (std::vector<double>{0.9, 0.8, 0.6, 0.5, 0.2}));
  const std::vector<double> recall{0.25, 0.5, 0.5, 0.75, 0.75}, precision{1, 2.0 / 3, 0.5, 0.6, 0.5};
  ASSERT_EQ(m.pr.x.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(m.pr.x[i], recall[i], kEps) << i;
    EXPECT_NEAR(m.pr.y[i], precision[i], kEps) << i;
  }
  // Step area: 1/4 (1 + 2/3 + 3/5) = 17/30.
  EXPECT_NEAR(value(m.auc_pr), 17.0 / 30, kEps);
  EXPECT_NEAR(value(m.extended_precision), (1 + 0.25) / 2, kEps);
  EXPECT_NEAR(value(m.recall_at_95_precision), 0.25, kEps);
  EXPECT_NEAR(value(m.f1_max), 2.0 / 3, kEps);  // at (P 3/5, R 3/4)
  EXPECT_NEAR(value(m.accuracy), 0.75, kEps);
  EXPECT_EQ(m.num_true_negatives, 2u);
}

TEST(MetricsStandard, RocTrueNegativesAreTheNegatives) {
  const Metrics m = kCaseB.run(Protocol::kStandard);
  // TPR = TP / 4 over q0, q2, q4 (q3 left out), FPR = FP / 2 over q1, q5:
  // (0,0) (0,1/4) (1/2,1/2) (1/2,3/4) (1,3/4): area 3/16 + 3/8 = 9/16.
  EXPECT_NEAR(value(m.auc_roc), 9.0 / 16, kEps);
  EXPECT_EQ(m.roc.x, (std::vector<double>{0, 0, 0.5, 0.5, 1}));
  EXPECT_EQ(m.roc.y, (std::vector<double>{0, 0.25, 0.5, 0.75, 0.75}));
  EXPECT_TRUE(std::isinf(m.roc.thresholds.front()));
}

TEST(MetricsVprBench, TrueNegativesAreAlwaysWrong) {
  const Metrics m = kCaseB.run(Protocol::kVprBench);
  EXPECT_NEAR(value(m.accuracy), 0.5, kEps);  // 3 / 6
  // Positives 0.9, 0.8, 0.5 vs negatives 0.8, 0.6, 0.2: 3 + 2.5 + 1 = 6.5 of 9.
  EXPECT_NEAR(value(m.auc_roc), 13.0 / 18, kEps);
  // Recall = TP / 3: trapezoids 11/60 + 5/18 + 1/3 = 143/180.
  EXPECT_NEAR(value(m.auc_pr), 143.0 / 180, kEps);
}

TEST(MetricsRecallAtN, DenominatorsAndMapSizeLimit) {
  const Metrics standard = kCaseB.run(Protocol::kStandard, {}, {1, 2, 3, 4, 5});
  EXPECT_NEAR(value(standard.recall_at_n.at(1)), 0.75, kEps);
  EXPECT_NEAR(value(standard.recall_at_n.at(2)), 0.75, kEps);
  EXPECT_NEAR(value(standard.recall_at_n.at(3)), 1.0, kEps);  // q3's ground truth at rank 2
  EXPECT_NEAR(value(standard.recall_at_n.at(4)), 1.0, kEps);
  expect_undefined(standard.recall_at_n.at(5), "more than the 4 references");

  const Metrics vprbench = kCaseB.run(Protocol::kVprBench, {}, {1, 3});
  EXPECT_NEAR(value(vprbench.recall_at_n.at(1)), 0.5, kEps);  // 3 of all 6 queries
  EXPECT_NEAR(value(vprbench.recall_at_n.at(3)), 4.0 / 6, kEps);
}

TEST(MetricsRecallAtN, DefaultListsPerProtocol) {
  const Metrics standard = kCaseA.run(Protocol::kStandard);
  ASSERT_EQ(standard.recall_at_n.size(), 20u);
  EXPECT_EQ(standard.recall_at_n.begin()->first, 1);
  EXPECT_EQ(standard.recall_at_n.rbegin()->first, 20);
  // R = 4 < N: undefined, never a made-up number.
  expect_undefined(standard.recall_at_n.at(20), "more than");
  const Metrics vprbench = kCaseA.run(Protocol::kVprBench);
  ASSERT_EQ(vprbench.recall_at_n.size(), 19u);
  EXPECT_EQ(vprbench.recall_at_n.rbegin()->first, 19);
}

TEST(MetricsRecallAtN, RejectsNonPositiveN) { EXPECT_THROW(kCaseA.run(Protocol::kStandard, {}, {0}), Error); }

TEST(MetricsMap, MeanOverQueriesWithAMatch) {
  // Case B: AP = 1 / (rank + 1) with one ground-truth ref: 1, 1, 1/3, 1 for q0, q2, q3, q4.
  const Metrics m = kCaseB.run(Protocol::kStandard);
  EXPECT_NEAR(value(m.map), (3 + 1.0 / 3) / 4, kEps);
}

TEST(MetricsMap, SeveralGroundTruthRefsFromScoreRows) {
  // Row 0: ground truth {0, 2} at ranks 0 and 2: AP = (1/1 + 2/3) / 2 = 5/6.
  // Row 1: ground truth {1, 3} at ranks 1 and 3: AP = (1/2 + 2/4) / 2 = 1/2.
  // Row 2: a new place, left out. mAP = (5/6 + 1/2) / 2 = 2/3.
  ScoreMatrix scores(3, 4);
  scores.values = {0.9, 0.8, 0.5, 0.3, 0.4, 0.3, 0.2, 0.1, 0.1, 0.2, 0.3, 0.4};
  GroundTruth gt;
  gt.refs = {{0, 2}, {1, 3}, {}};
  MetricsOptions options;
  const Metrics m = compute_metrics(rank_queries(scores, gt, 4), gt, 4, {}, options);
  EXPECT_NEAR(value(m.map), 2.0 / 3, kEps);
  EXPECT_EQ(m.correct, (std::vector<bool>{true, false, false}));
}

TEST(MetricsDegenerate, AllCorrect) {
  const Case all({{0.9, Kind::kCorrect}, {0.7, Kind::kCorrect}, {0.4, Kind::kCorrect}});
  const Metrics vprbench = all.run(Protocol::kVprBench);
  EXPECT_EQ(value(vprbench.auc_roc), -1.0);  // the original's return value
  EXPECT_TRUE(vprbench.roc.x.empty());
  bool noted = false;
  for (const auto& note : vprbench.notes) noted = noted || note.find("-1") != std::string::npos;
  EXPECT_TRUE(noted);
  EXPECT_NEAR(value(vprbench.auc_pr), 1.0, kEps);
  EXPECT_NEAR(value(vprbench.extended_precision), 1.0, kEps);

  const Metrics standard = all.run(Protocol::kStandard);
  expect_undefined(standard.auc_roc, "no true negatives");
  EXPECT_NEAR(value(standard.auc_pr), 1.0, kEps);
  EXPECT_NEAR(value(standard.recall_at_100_precision), 1.0, kEps);
}

TEST(MetricsDegenerate, AllWrong) {
  const Case all({{0.9, Kind::kWrong}, {0.7, Kind::kWrong}, {0.4, Kind::kNewPlace}});
  const Metrics vprbench = all.run(Protocol::kVprBench);
  expect_undefined(vprbench.auc_pr, "no query's top-1 is correct");
  expect_undefined(vprbench.auc_roc, "one class");
  expect_undefined(vprbench.extended_precision, "no query's top-1 is correct");
  EXPECT_EQ(value(vprbench.accuracy), 0.0);
  EXPECT_EQ(value(vprbench.recall_at_n.at(1)), 0.0);
  EXPECT_TRUE(vprbench.tp_gaps.empty());

  const Metrics standard = all.run(Protocol::kStandard);
  EXPECT_EQ(value(standard.auc_pr), 0.0);
  EXPECT_EQ(value(standard.extended_precision), 0.0);
  EXPECT_EQ(value(standard.f1_max), 0.0);
  EXPECT_EQ(value(standard.auc_roc), 0.0);  // TPR stays 0
  EXPECT_EQ(value(standard.accuracy), 0.0);
}

TEST(MetricsDegenerate, SingleQuery) {
  const Metrics correct = Case({{0.5, Kind::kCorrect}}).run(Protocol::kVprBench);
  EXPECT_NEAR(value(correct.auc_pr), 1.0, kEps);
  EXPECT_EQ(value(correct.accuracy), 1.0);

  const Metrics new_place = Case({{0.5, Kind::kNewPlace}}).run(Protocol::kStandard);
  expect_undefined(new_place.accuracy, "no query has a match");
  expect_undefined(new_place.auc_pr, "no query has a match");
  expect_undefined(new_place.auc_roc, "no query has a match");
  expect_undefined(new_place.recall_at_n.at(1), "no query has a match");
  expect_undefined(new_place.map, "no query has a match");
}

TEST(MetricsDegenerate, NoQueries) {
  const Metrics m = Case({}).run(Protocol::kStandard);
  expect_undefined(m.auc_pr, "no queries");
  expect_undefined(m.auc_roc, "no queries");
  expect_undefined(m.accuracy, "no queries");
  EXPECT_EQ(m.num_queries, 0u);
}

TEST(MetricsNaN, QueriesWithoutFiniteScoreAreWrongAndReported) {
  Case c({{0.9, Kind::kCorrect}, {0.8, Kind::kCorrect}, {0.1, Kind::kWrong}});
  c.rankings[1].num_nan = 2;  // some NaNs, top-1 still finite: counts as usual
  c.rankings[2].num_nan = 4;  // all NaN: no answer
  c.rankings[2].top1_ref = -1;
  c.rankings[2].top1_score = -std::numeric_limits<double>::infinity();
  const Metrics m = c.run(Protocol::kVprBench);
  EXPECT_EQ(m.num_non_finite_queries, 2u);
  EXPECT_EQ(m.num_nan_scores, 6u);
  EXPECT_EQ(m.num_infinite_scores, 0u);
  EXPECT_EQ(m.correct, (std::vector<bool>{true, true, false}));
  ASSERT_FALSE(m.notes.empty());
  EXPECT_NE(m.notes.front().find("NaN"), std::string::npos);
  // The unanswered query enters only at threshold -inf: P = [2/3, 1, 1, 1], R = [1, 1, 1/2, 0].
  EXPECT_NEAR(value(m.auc_pr), 1.0, kEps);
  EXPECT_NEAR(value(m.auc_roc), 1.0, kEps);
  EXPECT_TRUE(std::isinf(m.pr.thresholds.front()));
}

TEST(MetricsNaN, InfiniteScoresAreCountedAndNamedInTheNote) {
  Case c({{0.9, Kind::kCorrect}, {0.8, Kind::kCorrect}, {0.1, Kind::kWrong}});
  c.rankings[0].num_infinite = 1;
  c.rankings[2].num_nan = 1;
  c.rankings[2].num_infinite = 2;
  const Metrics m = c.run(Protocol::kVprBench);
  EXPECT_EQ(m.num_non_finite_queries, 2u);
  EXPECT_EQ(m.num_nan_scores, 1u);
  EXPECT_EQ(m.num_infinite_scores, 3u);
  ASSERT_FALSE(m.notes.empty());
  EXPECT_EQ(m.notes.front().rfind("2 queries have non-finite scores (1 NaN, 3 infinite pairs)", 0), 0u) << m.notes[0];
}

// A producer's +inf top-1 score is no answer either (rank_queries never gives one; a streaming search might).
TEST(MetricsNaN, InfiniteTopScoreFromAProducerIsTreatedAsNoAnswer) {
  Case c({{0.9, Kind::kCorrect}, {std::numeric_limits<double>::infinity(), Kind::kCorrect}});
  const Metrics m = c.run(Protocol::kVprBench);
  EXPECT_EQ(m.correct, (std::vector<bool>{true, false}));
}

TEST(MetricsNaN, NanTopScoreFromAProducerIsTreatedAsNoAnswer) {
  Case c({{0.9, Kind::kCorrect}, {std::nan(""), Kind::kCorrect}});
  const Metrics m = c.run(Protocol::kVprBench);
  EXPECT_EQ(m.correct, (std::vector<bool>{true, false}));
  ASSERT_TRUE(m.auc_pr.value.has_value());
  EXPECT_FALSE(std::isnan(*m.auc_pr.value));
}

TEST(MetricsTiming, RmfNeedsTiming) {
  const Metrics m = kCaseA.run(Protocol::kVprBench);
  expect_undefined(m.rmf, "t_e unknown");
  EXPECT_EQ(value(m.tmf), 3.0);
  expect_undefined(m.pcu, "compute_pcu");
}

TEST(MetricsInput, MismatchedSizesThrow) {
  Case c({{0.9, Kind::kCorrect}});
  c.gt.refs.push_back({1});
  EXPECT_THROW(c.run(Protocol::kStandard), Error);
}

TEST(MetricsProtocol, ParseAndName) {
  EXPECT_EQ(parse_protocol("standard"), Protocol::kStandard);
  EXPECT_EQ(parse_protocol("vprbench"), Protocol::kVprBench);
  EXPECT_EQ(protocol_name(Protocol::kVprBench), "vprbench");
  EXPECT_EQ(protocol_name(Protocol::kStandard), "standard");
  EXPECT_THROW(parse_protocol("VPR-Bench"), Error);
}

}  // namespace
}  // namespace vprbench
