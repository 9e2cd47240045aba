#include "vprbench/search/dense_scorer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <cblas.h>

#include "vprbench/core/error.h"
#include "vprbench/core/parallel.h"

namespace vprbench {

namespace {

// L2-normalises every row in float64 (then stores it as float32), as the float64 path normalised before; returns
// which rows were zero (left zero).
std::vector<bool> dense_normalise_rows(DenseMatrix& m) {
  std::vector<bool> zero(m.rows, false);
  for (std::size_t i = 0; i < m.rows; ++i) {
    float* row = m.values.data() + i * m.dims;
    double norm = 0;
    for (std::size_t k = 0; k < m.dims; ++k) norm += static_cast<double>(row[k]) * static_cast<double>(row[k]);
    if (norm == 0) {
      zero[i] = true;
      continue;
    }
    const double inv = 1.0 / std::sqrt(norm);
    for (std::size_t k = 0; k < m.dims; ++k) row[k] = static_cast<float>(static_cast<double>(row[k]) * inv);
  }
  return zero;
}

double dense_l1_sum(const float* a, const float* b, std::size_t n) {
  // Four float64 partial sums: the compiler vectorises them; float64 keeps the sum as the float64 loop did.
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += std::fabs(static_cast<double>(a[i]) - static_cast<double>(b[i]));
    s1 += std::fabs(static_cast<double>(a[i + 1]) - static_cast<double>(b[i + 1]));
    s2 += std::fabs(static_cast<double>(a[i + 2]) - static_cast<double>(b[i + 2]));
    s3 += std::fabs(static_cast<double>(a[i + 3]) - static_cast<double>(b[i + 3]));
  }
  for (; i < n; ++i) s0 += std::fabs(static_cast<double>(a[i]) - static_cast<double>(b[i]));
  return (s0 + s1) + (s2 + s3);
}

constexpr std::size_t kL1RefTile = 64;  // refs a thread keeps hot in cache while every query of the block passes

}  // namespace

std::string dense_similarity_name(DenseSimilarity similarity) {
  switch (similarity) {
    case DenseSimilarity::kDot:
      return "dot";
    case DenseSimilarity::kCosine:
      return "cosine";
    case DenseSimilarity::kL1VprBench:
      return "l1 (1 - sum|q-r|/65536)";
    case DenseSimilarity::kL1Standard:
      return "l1 (1/(1 + sum|q-r|/D))";
  }
  return "?";
}

DenseScorer::DenseScorer(DenseMatrix queries, DenseMatrix refs, DenseSimilarity similarity, int threads)
    : queries_(std::move(queries)), refs_(std::move(refs)), similarity_(similarity), threads_(threads) {
  if (queries_.rows && refs_.rows && queries_.dims != refs_.dims)
    throw Error("dense search: query descriptors have " + std::to_string(queries_.dims) + " dims, refs " +
                std::to_string(refs_.dims));
  if (queries_.values.size() != queries_.rows * queries_.dims || refs_.values.size() != refs_.rows * refs_.dims)
    throw Error("dense search: descriptor matrix holds the wrong number of values");
  if (similarity_ == DenseSimilarity::kCosine) {
    zero_queries_ = dense_normalise_rows(queries_);
    zero_refs_ = dense_normalise_rows(refs_);
  } else {
    zero_queries_.assign(queries_.rows, false);
    zero_refs_.assign(refs_.rows, false);
  }
}

double DenseScorer::l1_similarity(double l1) const {
  if (similarity_ == DenseSimilarity::kL1VprBench) return 1.0 - l1 / 65536.0;
  return 1.0 / (1.0 + l1 / static_cast<double>(queries_.dims));
}

void DenseScorer::score_block(std::size_t q0, std::size_t q1, std::size_t r0, std::size_t r1, double* out,
                              std::size_t ld) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t m = q1 - q0, n = r1 - r0, d = queries_.dims;
  if (m == 0 || n == 0) return;
  if (is_inner_product(similarity_)) {
    gemm_.resize(m * n);
    if (d == 0)
      std::fill(gemm_.begin(), gemm_.end(), 0.0f);
    else
      cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasTrans, static_cast<int>(m), static_cast<int>(n),
                  static_cast<int>(d), 1.0f, queries_.row(q0), static_cast<int>(d), refs_.row(r0), static_cast<int>(d),
                  0.0f, gemm_.data(), static_cast<int>(n));
    const double nan = std::nan("");
    // The copy-out to doubles writes 8 bytes per score: on all threads, it is a tenth of the GEMM's time.
    parallel_for_index(m, resolve_threads(threads_), [&](std::size_t i) {
      double* row = out + i * ld;
      const float* g = gemm_.data() + i * n;
      if (zero_queries_[q0 + i]) {
        std::fill(row, row + n, nan);
        return;
      }
      for (std::size_t j = 0; j < n; ++j) row[j] = zero_refs_[r0 + j] ? nan : static_cast<double>(g[j]);
    });
  } else {
    const std::size_t tiles = (n + kL1RefTile - 1) / kL1RefTile;
    parallel_for_index(tiles, threads_, [&](std::size_t t) {
      const std::size_t j0 = t * kL1RefTile, j1 = std::min(n, j0 + kL1RefTile);
      for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = j0; j < j1; ++j)
          out[i * ld + j] = l1_similarity(dense_l1_sum(queries_.row(q0 + i), refs_.row(r0 + j), d));
    });
  }
  kernel_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void DenseScorer::score_pairs(std::size_t q, const std::vector<int>& refs, double* out) const {
  const std::size_t d = queries_.dims;
  for (std::size_t i = 0; i < refs.size(); ++i) {
    const auto r = static_cast<std::size_t>(refs[i]);
    if (is_inner_product(similarity_)) {
      if (zero_queries_[q] || zero_refs_[r]) {
        out[i] = std::nan("");
        continue;
      }
      double dot = 0;
      for (std::size_t k = 0; k < d; ++k)
        dot += static_cast<double>(queries_.row(q)[k]) * static_cast<double>(refs_.row(r)[k]);
      out[i] = dot;
    } else {
      out[i] = l1_similarity(dense_l1_sum(queries_.row(q), refs_.row(r), d));
    }
  }
}

}  // namespace vprbench
