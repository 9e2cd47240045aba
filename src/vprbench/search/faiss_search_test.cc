// The Faiss backend against the exact search (the oracle: stream_search, itself checked against rank_queries), and
// the --search syntax.
#include "vprbench/search/faiss_search.h"

#include <random>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/search/stream_search.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

DenseMatrix random_rows(std::mt19937& rng, std::size_t rows, std::size_t dims) {
  std::normal_distribution<float> normal;
  DenseMatrix m;
  m.rows = rows;
  m.dims = dims;
  for (std::size_t i = 0; i < rows * dims; ++i) m.values.push_back(normal(rng));
  return m;
}

TEST(FaissSearch, FlatIndexFindsTheExactTopKAndRanksWithinIt) {
  std::mt19937 rng(5);
  const std::size_t q = 30, r = 400, d = 16, k = 5;
  GroundTruth gt;
  for (std::size_t i = 0; i < q; ++i) gt.refs.push_back({static_cast<int>(i * 13 % r), static_cast<int>(i)});
  DenseScorer exact(random_rows(rng, q, d), random_rows(rng, r, d), DenseSimilarity::kCosine, 1);
  const auto want = stream_search(exact, gt, k).rankings;
  const auto got = faiss_search(exact, gt, k, parse_search_backend("faiss:Flat"), 1);
  ASSERT_EQ(got.rankings.size(), q);
  for (std::size_t i = 0; i < q; ++i) {
    // Random Gaussian scores have no ties: the same refs in the same order, and the scores to float rounding.
    EXPECT_EQ(got.rankings[i].top_refs, want[i].top_refs) << i;
    EXPECT_EQ(got.rankings[i].top1_ref, want[i].top1_ref) << i;
    EXPECT_NEAR(got.rankings[i].top1_score, want[i].top1_score, 1e-5) << i;
    // Ranks within the top K are the exact ones; those beyond are not reported.
    std::vector<std::size_t> within;
    for (const std::size_t rank : want[i].gt_ranks)
      if (rank < k) within.push_back(rank);
    EXPECT_EQ(got.rankings[i].gt_ranks, within) << i;
  }
  EXPECT_EQ(got.metric, "inner product");
}

// train=N trains on a sample of the map; the index is still filled with every ref. An IVF with as many lists
// as refs probed in full is exact whatever it was trained on, so the top K must equal Flat's.
TEST(FaissSearch, TrainsOnASampleWhenAskedAndRefusesABadSize) {
  std::mt19937 rng(8);
  const std::size_t q = 20, r = 300, d = 8, k = 4;
  GroundTruth gt;
  for (std::size_t i = 0; i < q; ++i) gt.refs.push_back({static_cast<int>(i)});
  DenseScorer exact(random_rows(rng, q, d), random_rows(rng, r, d), DenseSimilarity::kCosine, 1);
  const auto flat = faiss_search(exact, gt, k, parse_search_backend("faiss:Flat"), 1);
  const auto sampled = faiss_search(exact, gt, k, parse_search_backend("faiss:IVF4,Flat;nprobe=4;train=60"), 1);
  for (std::size_t i = 0; i < q; ++i) EXPECT_EQ(sampled.rankings[i].top_refs, flat.rankings[i].top_refs) << i;
  for (const std::string bad : {"0", "2.5", "301"}) {
    const std::string e =
        testing::error_of([&] { faiss_search(exact, gt, k, parse_search_backend("faiss:IVF4,Flat;train=" + bad), 1); });
    EXPECT_NE(e.find("train=" + bad + " must be a whole number of refs from 1 to the map's 300"), std::string::npos)
        << e;
  }
}

TEST(FaissSearch, RefusesL1ZeroRowsAndBadFactoriesInOneLine) {
  std::mt19937 rng(6);
  GroundTruth gt;
  gt.refs = {{0}, {1}};
  DenseScorer l1(random_rows(rng, 2, 8), random_rows(rng, 10, 8), DenseSimilarity::kL1Standard, 1);
  const std::string e1 = testing::error_of([&] { faiss_search(l1, gt, 3, parse_search_backend("faiss:Flat"), 1); });
  EXPECT_NE(e1.find("which no Faiss index serves"), std::string::npos) << e1;
  DenseScorer dot(random_rows(rng, 2, 8), random_rows(rng, 10, 8), DenseSimilarity::kDot, 1);
  const std::string e2 =
      testing::error_of([&] { faiss_search(dot, gt, 3, parse_search_backend("faiss:Nonsense7"), 1); });
  EXPECT_NE(e2.find("--search faiss:Nonsense7: Faiss refused it"), std::string::npos) << e2;
  EXPECT_EQ(e2.find('\n'), std::string::npos) << e2;
  DenseMatrix zero = random_rows(rng, 10, 8);
  std::fill(zero.values.begin(), zero.values.begin() + 8, 0.0f);
  DenseScorer cosine(random_rows(rng, 2, 8), std::move(zero), DenseSimilarity::kCosine, 1);
  const std::string e3 = testing::error_of([&] { faiss_search(cosine, gt, 3, parse_search_backend("faiss:Flat"), 1); });
  EXPECT_NE(e3.find("1 reference descriptors are zero"), std::string::npos) << e3;
}

TEST(SearchBackend, ParsesExactAndFaissWithParameters) {
  EXPECT_TRUE(parse_search_backend("exact").exact());
  const SearchBackend ivf = parse_search_backend("faiss:IVF1024,Flat;nprobe=16;efSearch=64");
  EXPECT_EQ(ivf.faiss_factory, "IVF1024,Flat");
  ASSERT_EQ(ivf.parameters.size(), 2u);
  EXPECT_EQ(ivf.parameters[0], (std::pair<std::string, std::string>{"nprobe", "16"}));
  EXPECT_EQ(ivf.text(), "faiss:IVF1024,Flat;nprobe=16;efSearch=64");
  for (const char* bad : {"fast", "faiss:", "faiss:Flat;nprobe", "faiss:Flat;nprobe=x", "faiss:Flat;n=1;n=2"}) {
    const std::string e = testing::error_of([&] { parse_search_backend(bad); });
    EXPECT_EQ(e.rfind(std::string("--search '") + bad + "'", 0), 0u) << e;
  }
}

TEST(DenseScorer, KernelsAgreeWithThePairwiseDefinitions) {
  std::mt19937 rng(8);
  const DenseMatrix q = random_rows(rng, 5, 33), r = random_rows(rng, 70, 33);
  for (const auto kind :
       {DenseSimilarity::kDot, DenseSimilarity::kCosine, DenseSimilarity::kL1VprBench, DenseSimilarity::kL1Standard}) {
    DenseScorer scorer(q, r, kind, 2);
    std::vector<double> block(5 * 70);
    scorer.score_block(0, 5, 0, 70, block.data(), 70);
    for (std::size_t i = 0; i < 5; ++i)
      for (std::size_t j = 0; j < 70; ++j) {
        // The definitions, in float64, on the raw rows.
        double dot = 0, qq = 0, rr = 0, l1 = 0;
        for (std::size_t k = 0; k < 33; ++k) {
          const double a = q.row(i)[k], b = r.row(j)[k];
          dot += a * b, qq += a * a, rr += b * b, l1 += std::abs(a - b);
        }
        const double want = kind == DenseSimilarity::kDot          ? dot
                            : kind == DenseSimilarity::kCosine     ? dot / std::sqrt(qq * rr)
                            : kind == DenseSimilarity::kL1VprBench ? 1.0 - l1 / 65536.0
                                                                   : 1.0 / (1.0 + l1 / 33.0);
        EXPECT_NEAR(block[i * 70 + j], want, 1e-5 * (1 + std::abs(want))) << dense_similarity_name(kind);
      }
  }
}

}  // namespace
}  // namespace vprbench
