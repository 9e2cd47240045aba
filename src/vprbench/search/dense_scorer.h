#pragma once
// Exact scores of one dense float vector per image, in blocks: dot and cosine by BLAS sgemm, L1 by a blocked
// kernel (docs/search.md). The descriptors are held once, as float32: O((Q + R) D) memory.
#include <cstddef>
#include <string>
#include <vector>

#include "vprbench/search/block_scorer.h"

namespace vprbench {

// How two dense descriptors are compared; higher = more similar in every case.
enum class DenseSimilarity {
  kDot,         // q . r
  kCosine,      // q . r / (|q| |r|): rows are normalised here (in float64, then stored as float32); a zero row
                // scores NaN with everything
  kL1VprBench,  // 1 - sum |q - r| / 65536 (the original's cnn L1 under the vprbench protocol)
  kL1Standard,  // 1 / (1 + sum |q - r| / D)
};

std::string dense_similarity_name(DenseSimilarity similarity);
// True for the two that an inner-product index serves (Faiss IndexFlatIP and its kin).
inline bool is_inner_product(DenseSimilarity s) { return s == DenseSimilarity::kDot || s == DenseSimilarity::kCosine; }

// Row-major (rows, dims) float32 descriptors.
struct DenseMatrix {
  std::vector<float> values;
  std::size_t rows = 0, dims = 0;
  const float* row(std::size_t i) const { return values.data() + i * dims; }
};

class DenseScorer : public BlockScorer {
 public:
  // `threads` is for the L1 kernel (BLAS threads itself). Throws vprbench::Error when the dims differ.
  DenseScorer(DenseMatrix queries, DenseMatrix refs, DenseSimilarity similarity, int threads);
  std::size_t num_queries() const override { return queries_.rows; }
  std::size_t num_refs() const override { return refs_.rows; }
  void score_block(std::size_t q0, std::size_t q1, std::size_t r0, std::size_t r1, double* out,
                   std::size_t ld) override;
  void score_pairs(std::size_t q, const std::vector<int>& refs, double* out) const override;
  // The L1 kernel is one function for blocks and pairs alike; sgemm rounds a block differently from a lone pair.
  bool pair_scores_exact() const override { return !is_inner_product(similarity_); }

  const DenseScorer* dense() const override { return this; }
  DenseSimilarity similarity() const { return similarity_; }
  // The descriptors as scored (normalised for cosine), for an index (Faiss) built on them.
  const DenseMatrix& queries() const { return queries_; }
  const DenseMatrix& refs() const { return refs_; }
  // Rows that were zero (cosine only: their scores are NaN).
  const std::vector<bool>& zero_queries() const { return zero_queries_; }
  const std::vector<bool>& zero_refs() const { return zero_refs_; }
  // Turns a sum of absolute differences into the similarity (L1 kinds).
  double l1_similarity(double l1) const;

 private:
  DenseMatrix queries_, refs_;
  DenseSimilarity similarity_;
  int threads_;
  std::vector<bool> zero_queries_, zero_refs_;
  std::vector<float> gemm_;  // one block of sgemm output
};

}  // namespace vprbench
