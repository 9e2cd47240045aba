// The streaming search against rank_queries on the whole matrix (the oracle: the matrix-at-once ranking that the
// metrics used before), on random rows full of ties, NaN, infinities and soft refs, fed in every block shape.
#include "vprbench/search/streaming_ranker.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/search/soft_exclusion.h"
#include "vprbench/search/stream_search.h"

namespace vprbench {
namespace {

struct RandomCase {
  ScoreMatrix scores;
  GroundTruth gt;
};

// Scores from a few values (so that ties are everywhere), with NaN and +-inf sprinkled; ground truth with
// duplicates and empty lists; soft refs (some out of range, some also ground truth) when `soft`.
RandomCase random_case(std::mt19937& rng, std::size_t q, std::size_t r, bool soft) {
  RandomCase c;
  c.scores = ScoreMatrix(q, r);
  std::uniform_int_distribution<int> level(0, 6), kind(0, 19), pick(0, static_cast<int>(r) - 1), count(0, 4);
  const double inf = std::numeric_limits<double>::infinity();
  const int bad_rows = std::uniform_int_distribution<int>(0, 3)(rng);
  for (std::size_t i = 0; i < q; ++i) {
    const bool all_bad = static_cast<int>(i) < bad_rows && i % 2 == 1;
    for (std::size_t j = 0; j < r; ++j) {
      const int k = all_bad ? 0 : kind(rng);
      c.scores.at(i, j) = k == 0 ? std::nan("") : k == 1 ? inf : k == 2 ? -inf : 0.25 * level(rng) - 0.5;
    }
  }
  c.gt.refs.resize(q);
  for (std::size_t i = 0; i < q; ++i)
    for (int n = count(rng); n > 0; --n) c.gt.refs[i].push_back(pick(rng));
  if (soft) {
    c.gt.soft_refs.resize(q);
    for (std::size_t i = 0; i < q; ++i) {
      for (int n = count(rng); n > 0; --n) c.gt.soft_refs[i].push_back(pick(rng));
      if (kind(rng) == 0) c.gt.soft_refs[i].push_back(static_cast<int>(r) + 3);  // out of range: skipped
      if (kind(rng) < 3 && !c.gt.refs[i].empty()) c.gt.soft_refs[i].push_back(c.gt.refs[i][0]);
    }
  }
  return c;
}

std::vector<QueryRanking> oracle(const RandomCase& c, std::size_t k) {
  ScoreMatrix moved = c.scores;
  if (!c.gt.soft_refs.empty()) move_soft_refs_to_bottom(moved, c.gt.soft_refs);
  return rank_queries(moved, c.gt, k);
}

void expect_same(const std::vector<QueryRanking>& got, const std::vector<QueryRanking>& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t q = 0; q < want.size(); ++q) {
    const auto same_score = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
    EXPECT_EQ(got[q].top1_ref, want[q].top1_ref) << what << " query " << q;
    EXPECT_TRUE(same_score(got[q].top1_score, want[q].top1_score)) << what << " query " << q;
    EXPECT_EQ(got[q].top_refs, want[q].top_refs) << what << " query " << q;
    ASSERT_EQ(got[q].top_scores.size(), want[q].top_scores.size()) << what << " query " << q;
    for (std::size_t i = 0; i < want[q].top_scores.size(); ++i)
      EXPECT_TRUE(same_score(got[q].top_scores[i], want[q].top_scores[i])) << what << " query " << q << " #" << i;
    EXPECT_EQ(got[q].gt_ranks, want[q].gt_ranks) << what << " query " << q;
    EXPECT_EQ(got[q].num_nan, want[q].num_nan) << what << " query " << q;
    EXPECT_EQ(got[q].num_infinite, want[q].num_infinite) << what << " query " << q;
  }
}

// Scores as the matrix holds them, but a first guess of each pair that is a little off for some: the search
// must notice and recount those queries.
class OffGuessScorer : public MatrixScorer {
 public:
  explicit OffGuessScorer(const ScoreMatrix& m) : MatrixScorer(m) {}
  bool pair_scores_exact() const override { return true; }  // a lie: the recount must catch it
  void score_pairs(std::size_t q, const std::vector<int>& refs, double* out) const override {
    MatrixScorer::score_pairs(q, refs, out);
    for (std::size_t i = 0; i < refs.size(); ++i)
      if ((q + i) % 3 == 0) out[i] = std::isfinite(out[i]) ? std::nextafter(out[i], 1e9) : 0.5;
  }
};

TEST(StreamingRanker, EqualsRankQueriesOnRandomRowsInEveryBlockShape) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 30; ++trial) {
    const std::size_t q = 1 + rng() % 9, r = 1 + rng() % 40;
    const RandomCase c = random_case(rng, q, r, trial % 2 == 1);
    for (const std::size_t k : {std::size_t{0}, std::size_t{1}, std::size_t{3}, std::size_t{7}, r, r + 5}) {
      const auto want = oracle(c, k);
      for (const std::size_t qb : {std::size_t{1}, std::size_t{2}, q}) {
        for (const std::size_t rb : {std::size_t{1}, std::size_t{3}, std::size_t{16}, r}) {
          MatrixScorer exact(c.scores);
          StreamSearchOptions options;
          options.query_block = qb;
          options.ref_block = rb;
          options.threads = trial % 5 == 0 ? 2 : 1;
          const std::string what = "trial " + std::to_string(trial) + " k " + std::to_string(k) + " blocks " +
                                   std::to_string(qb) + "x" + std::to_string(rb);
          const auto got = stream_search(exact, c.gt, k, options);
          EXPECT_EQ(got.recounted, 0u) << what;
          expect_same(got.rankings, want, what);
          OffGuessScorer off(c.scores);
          expect_same(stream_search(off, c.gt, k, options).rankings, want, what + " (guesses off)");
        }
      }
    }
  }
}

// A scorer that counts its lone-pair calls and gives off values there, as a GEMM's lone pair may round.
class CountingPairScorer : public MatrixScorer {
 public:
  explicit CountingPairScorer(const ScoreMatrix& m) : MatrixScorer(m) {}
  void score_pairs(std::size_t q, const std::vector<int>& refs, double* out) const override {
    ++calls;
    MatrixScorer::score_pairs(q, refs, out);
    for (std::size_t i = 0; i < refs.size(); ++i)
      if (std::isfinite(out[i])) out[i] = std::nextafter(out[i], 1e9);
  }
  mutable std::atomic<int> calls{0};
};

// When one ref block holds every ref, the ground-truth scores come from the rows themselves: no pair is scored
// twice, and the rankings are the block values' own. With smaller ref blocks the pairs are scored first.
TEST(StreamingRanker, WholeRowsReadTheGroundTruthScoresOffTheRow) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 10; ++trial) {
    const std::size_t q = 2 + rng() % 7, r = 3 + rng() % 30;
    const RandomCase c = random_case(rng, q, r, trial % 2 == 1);
    StreamSearchOptions options;
    options.ref_block = r;
    CountingPairScorer whole(c.scores);
    const auto got = stream_search(whole, c.gt, 5, options);
    EXPECT_EQ(whole.calls.load(), 0) << "trial " << trial;
    EXPECT_EQ(got.recounted, 0u);
    expect_same(got.rankings, oracle(c, 5), "trial " + std::to_string(trial));
    options.ref_block = r - 1;
    CountingPairScorer split(c.scores);
    stream_search(split, c.gt, 5, options);
    EXPECT_GT(split.calls.load(), 0) << "trial " << trial;
  }
}

// Segments of a row may come in any order; the ranker's answer does not depend on it.
TEST(StreamingRanker, SegmentsInReverseOrderAndNoGuesses) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const std::size_t q = 1 + rng() % 5, r = 2 + rng() % 30;
    const RandomCase c = random_case(rng, q, r, trial % 2 == 0);
    const std::size_t k = 1 + rng() % (r + 2);
    StreamingRanker ranker(c.gt, r, k);  // no set_guesses: every query with ground truth is recounted
    const std::size_t seg = 1 + rng() % r;
    const auto feed = [&](std::size_t i) {
      for (std::size_t end = r; end > 0;) {
        const std::size_t begin = end > seg ? end - seg : 0;
        ranker.add(i, begin, c.scores.row(i) + begin, end - begin);
        end = begin;
      }
    };
    for (std::size_t i = 0; i < q; ++i) feed(i);
    for (const std::size_t i : ranker.queries_to_recount()) {
      ranker.begin_recount(i);
      feed(i);
    }
    expect_same(ranker.finish(), oracle(c, k), "trial " + std::to_string(trial));
  }
}

TEST(StreamingRanker, HandWorkedRowWithSoftRefs) {
  // Row: 0.9 0.5(soft) NaN 0.7 0.2; positives {3, 4}, soft {1}. The soft ref goes just below 0.2.
  ScoreMatrix m(1, 5);
  const double values[] = {0.9, 0.5, std::nan(""), 0.7, 0.2};
  std::copy(values, values + 5, m.row(0));
  GroundTruth gt;
  gt.refs = {{4, 3}};
  gt.soft_refs = {{1}};
  MatrixScorer scorer(m);
  const auto got = stream_search(scorer, gt, 5).rankings;
  EXPECT_EQ(got[0].top_refs, (std::vector<int>{0, 3, 4, 1, 2}));
  EXPECT_EQ(got[0].gt_ranks, (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(got[0].num_nan, 1u);
  EXPECT_LT(got[0].top_scores[3], 0.2);
}

TEST(StreamingRanker, BadGroundTruthIsAOneLineError) {
  GroundTruth gt;
  gt.refs = {{7}};
  try {
    StreamingRanker ranker(gt, 3, 1);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ref 7"), std::string::npos) << e.what();
  }
  ScoreMatrix m(2, 3);
  MatrixScorer scorer(m);
  EXPECT_THROW(stream_search(scorer, gt, 1), Error);  // 2 rows, 1 ground-truth query
}

}  // namespace
}  // namespace vprbench
