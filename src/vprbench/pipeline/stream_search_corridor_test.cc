// The streamed search against the matrix-at-once ranking (rank_queries, the oracle the metrics used before) on
// real data: corridor's ten precomputed score matrices fed in odd-sized blocks, and hog on corridor's images
// (its own match_all on blocks of refs). Rankings and every metric must be equal, under both protocols.
#include <gtest/gtest.h>

#include "vprbench/dataset/dataset.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/search/block_scorer.h"
#include "vprbench/search/query_ranking.h"
#include "vprbench/search/stream_search.h"
#include "vprbench/technique/precomputed.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/technique_scores.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

void expect_same_metrics(const Metrics& a, const Metrics& b, const std::string& what) {
  const auto same = [&](const MetricValue& x, const MetricValue& y, const char* name) {
    EXPECT_EQ(x.value.has_value(), y.value.has_value()) << what << " " << name;
    if (x.value && y.value) {
      EXPECT_EQ(*x.value, *y.value) << what << " " << name;
    }
  };
  same(a.auc_pr, b.auc_pr, "auc_pr");
  same(a.auc_roc, b.auc_roc, "auc_roc");
  same(a.accuracy, b.accuracy, "accuracy");
  same(a.map, b.map, "map");
  same(a.extended_precision, b.extended_precision, "extended_precision");
  same(a.f1_max, b.f1_max, "f1_max");
  same(a.recall_at_100_precision, b.recall_at_100_precision, "r@100p");
  ASSERT_EQ(a.recall_at_n.size(), b.recall_at_n.size()) << what;
  for (const auto& [n, v] : a.recall_at_n) same(v, b.recall_at_n.at(n), "recall_at_n");
}

void expect_same_rankings(const std::vector<QueryRanking>& got, const std::vector<QueryRanking>& want,
                          const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t q = 0; q < want.size(); ++q) {
    EXPECT_EQ(got[q].top1_ref, want[q].top1_ref) << what << " query " << q;
    EXPECT_EQ(got[q].top_refs, want[q].top_refs) << what << " query " << q;
    EXPECT_EQ(got[q].gt_ranks, want[q].gt_ranks) << what << " query " << q;
    EXPECT_EQ(got[q].num_nan, want[q].num_nan) << what << " query " << q;
  }
}

TEST(StreamSearchCorridor, TenPrecomputedMatricesInBlocksGiveTheSameRankingsAndMetrics) {
  VPRBENCH_REQUIRE_SHARED(precomputed, "reference_outputs/vprbench_precomputed/corridor");
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  const Dataset dataset = load_dataset(corridor);
  std::size_t matrices = 0;
  for (const auto& entry : std::filesystem::directory_iterator(precomputed)) {
    if (!std::filesystem::exists(entry.path() / "similarity.npy")) continue;
    ++matrices;
    const auto output =
        testing::load_precomputed_whole({(entry.path() / "similarity.npy").string(), false, ""}, "corridor");
    for (const Protocol protocol : {Protocol::kStandard, Protocol::kVprBench}) {
      MetricsOptions options;
      options.protocol = protocol;
      const std::size_t k = 25;
      const auto want = rank_queries(output.scores, dataset.ground_truth, k);
      MatrixScorer scorer(output.scores);
      StreamSearchOptions stream;
      stream.query_block = 7;
      stream.ref_block = 13;
      const auto got = stream_search(scorer, dataset.ground_truth, k, stream).rankings;
      const std::string what = entry.path().filename().string() + " " + protocol_name(protocol);
      expect_same_rankings(got, want, what);
      const TechniqueTiming timing;
      expect_same_metrics(compute_metrics(got, dataset.ground_truth, dataset.num_refs, timing, options),
                          compute_metrics(want, dataset.ground_truth, dataset.num_refs, timing, options), what);
    }
  }
  EXPECT_EQ(matrices, 10u);
}

TEST(StreamSearchCorridor, HogStreamedOnBlocksOfRefsEqualsItsWholeMatrix) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  const Dataset dataset = load_dataset(corridor);
  auto hog = create_technique("hog");
  TechniqueOutput streamed = hog->evaluate(dataset, RunContext{});
  ASSERT_TRUE(streamed.scorer);
  // The whole matrix: one block of everything, i.e. match_all on the whole map.
  ScoreMatrix whole_scores(dataset.num_queries, dataset.num_refs);
  streamed.scorer->score_block(0, whole_scores.rows, 0, whole_scores.cols, whole_scores.values.data(),
                               whole_scores.cols);
  struct {
    ScoreMatrix scores;
    TechniqueTiming timing;
  } whole{whole_scores, streamed.timing};
  StreamSearchOptions stream;
  stream.query_block = 32;
  stream.ref_block = 17;
  const std::size_t k = 20;
  const auto got = stream_search(*streamed.scorer, dataset.ground_truth, k, stream).rankings;
  const auto want = rank_queries(whole.scores, dataset.ground_truth, k);
  expect_same_rankings(got, want, "hog");
  MetricsOptions options;
  expect_same_metrics(compute_metrics(got, dataset.ground_truth, dataset.num_refs, whole.timing, options),
                      compute_metrics(want, dataset.ground_truth, dataset.num_refs, whole.timing, options), "hog");
}

}  // namespace
}  // namespace vprbench
