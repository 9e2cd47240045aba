#include "vprbench/pipeline/array_evaluation.h"

#include <algorithm>
#include <cmath>

#include <cblas.h>

#include "vprbench/core/error.h"
#include "vprbench/core/parallel.h"
#include "vprbench/pipeline/evaluate_one.h"
#include "vprbench/search/dense_scorer.h"
#include "vprbench/search/faiss_search.h"
#include "vprbench/search/soft_exclusion.h"

namespace vprbench::pipeline {

namespace {

// About 8 MB of float64 scores per block: large enough for GEMM and the ranking to run at full speed, small
// enough that `threads` blocks never approach the size of a large score matrix.
constexpr std::size_t kArrayBlockValues = std::size_t{1} << 20;

GroundTruth array_gt_rows(const GroundTruth& gt, std::size_t first, std::size_t count) {
  GroundTruth slice;
  slice.refs.assign(gt.refs.begin() + static_cast<long>(first), gt.refs.begin() + static_cast<long>(first + count));
  if (!gt.soft_refs.empty())
    slice.soft_refs.assign(gt.soft_refs.begin() + static_cast<long>(first),
                           gt.soft_refs.begin() + static_cast<long>(first + count));
  return slice;
}

// Cosine: each row scaled to unit length in float64; a zero row is remembered (its cosine is undefined: NaN).
std::vector<bool> array_normalise_rows(DescriptorRows& d, const std::string& name, bool normalise) {
  std::vector<bool> zero(d.rows, false);
  for (std::size_t i = 0; i < d.rows; ++i) {
    double* row = d.values.data() + i * d.dims;
    double norm = 0;
    for (std::size_t k = 0; k < d.dims; ++k) norm += row[k] * row[k];
    if (!std::isfinite(norm)) throw Error(name + ": row " + std::to_string(i) + " holds NaN or infinity");
    if (!normalise) continue;
    if (norm == 0) {
      zero[i] = true;
      continue;
    }
    const double inv = 1.0 / std::sqrt(norm);
    for (std::size_t k = 0; k < d.dims; ++k) row[k] *= inv;
  }
  return zero;
}

// The float32 rows a Faiss index is built from (DenseScorer normalises them for cosine, as eval does).
DenseMatrix array_dense_rows(const DescriptorRows& d) {
  DenseMatrix m;
  m.rows = d.rows;
  m.dims = d.dims;
  m.values.assign(d.values.begin(), d.values.end());
  return m;
}

ArrayEvaluation evaluate_descriptors_by_faiss(DescriptorRows& query, const std::string& query_name, DescriptorRows& ref,
                                              const std::string& ref_name, const GroundTruth& gt, bool cosine,
                                              const SearchBackend& search, const MetricsOptions& options, int threads) {
  if (!gt.soft_refs.empty())
    throw Error("search " + search.text() +
                ": the ground truth has soft refs, which the exact search ranks last and a Faiss index would "
                "return; use search=\"exact\"");
  array_normalise_rows(query, query_name, false);  // the finiteness check only
  array_normalise_rows(ref, ref_name, false);
  const DenseScorer dense(array_dense_rows(query), array_dense_rows(ref),
                          cosine ? DenseSimilarity::kCosine : DenseSimilarity::kDot, resolve_threads(threads));
  const std::size_t depth = std::min(ranking_depth(options), ref.rows);
  FaissSearchResult found = faiss_search(dense, gt, depth, search, threads);
  // A ground-truth ref outside the top K has rank "K or later" (eval's rule), which RecallRate@N for N <= K reads
  // rightly; mAP, which needs every rank, is undefined.
  for (std::size_t q = 0; q < found.rankings.size(); ++q) found.rankings[q].gt_ranks.resize(gt.refs[q].size(), depth);
  ArrayEvaluation out;
  out.rankings = std::move(found.rankings);
  out.metrics = compute_metrics(out.rankings, gt, ref.rows, {}, options);
  out.metrics.map =
      MetricValue::undefined("not computed: the Faiss search (" + search.text() +
                             ") knows ground-truth ranks within the top " + std::to_string(depth) + " only");
  return out;
}

}  // namespace

ArrayEvaluation evaluate_score_rows(std::size_t rows, std::size_t cols, const ScoreRowSource& source,
                                    const GroundTruth& gt, const MetricsOptions& options, const TechniqueTiming& timing,
                                    int threads) {
  if (gt.num_queries() != rows)
    throw Error("ground truth has " + std::to_string(gt.num_queries()) + " queries but the scores have " +
                std::to_string(rows) + " rows");
  if (rows == 0 || cols == 0)
    throw Error("scores: the matrix is empty (" + std::to_string(rows) + " x " + std::to_string(cols) + ")");
  ArrayEvaluation out;
  out.rankings.resize(rows);
  const std::size_t depth = ranking_depth(options);
  const std::size_t per_block = std::max<std::size_t>(1, kArrayBlockValues / cols);
  const std::size_t blocks = (rows + per_block - 1) / per_block;
  parallel_for_index(blocks, threads, [&](std::size_t b) {
    const std::size_t first = b * per_block, count = std::min(per_block, rows - first);
    ScoreMatrix block(count, cols);
    source(first, block);
    const GroundTruth slice = array_gt_rows(gt, first, count);
    if (!slice.soft_refs.empty()) move_soft_refs_to_bottom(block, slice.soft_refs);
    auto ranked = rank_queries(block, slice, depth);
    std::move(ranked.begin(), ranked.end(), out.rankings.begin() + static_cast<long>(first));
  });
  out.metrics = compute_metrics(out.rankings, gt, cols, timing, options);
  return out;
}

DescriptorSimilarity descriptor_similarity_from(const std::string& text, const std::string& option) {
  if (text == "cosine") return DescriptorSimilarity::kCosine;
  if (text == "dot") return DescriptorSimilarity::kDot;
  throw Error(option + ": unknown similarity '" + text + "' (known: cosine, dot)");
}

SearchBackend descriptor_search_from(const std::string& text, const std::string& option) {
  try {
    return parse_search_backend(text);
  } catch (const Error& e) {
    // parse_search_backend names eval's flag; here the caller's option is named instead.
    std::string what = e.what();
    const std::string flag = "--search";
    if (what.rfind(flag, 0) == 0) what = option + what.substr(flag.size());
    throw Error(what);
  }
}

ArrayEvaluation evaluate_descriptor_rows(DescriptorRows query, const std::string& query_name, DescriptorRows ref,
                                         const std::string& ref_name, const GroundTruth& gt,
                                         DescriptorSimilarity similarity, const SearchBackend& search,
                                         const MetricsOptions& options, int threads) {
  if (query.dims != ref.dims)
    throw Error(query_name + ": descriptors have " + std::to_string(query.dims) + " dims but " + ref_name + " has " +
                std::to_string(ref.dims));
  if (query.dims == 0) throw Error(query_name + ": descriptors have 0 dims");
  const bool cosine = similarity == DescriptorSimilarity::kCosine;
  if (!search.exact())
    return evaluate_descriptors_by_faiss(query, query_name, ref, ref_name, gt, cosine, search, options, threads);
  const std::vector<bool> zero_query = array_normalise_rows(query, query_name, cosine);
  const std::vector<bool> zero_ref = array_normalise_rows(ref, ref_name, cosine);
  const int dims = static_cast<int>(query.dims), num_refs = static_cast<int>(ref.rows);
  ScopedLibraryThreads single(1, 1);  // the blocks are already spread over our threads
  const ScoreRowSource gemm_rows = [&](std::size_t first, ScoreMatrix& block) {
    cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, static_cast<int>(block.rows), num_refs, dims, 1.0,
                query.values.data() + first * query.dims, dims, ref.values.data(), dims, 0.0, block.values.data(),
                num_refs);
    for (std::size_t i = 0; i < block.rows; ++i)
      for (std::size_t j = 0; j < block.cols; ++j)
        if (zero_query[first + i] || zero_ref[j]) block.at(i, j) = std::nan("");
  };
  return evaluate_score_rows(query.rows, ref.rows, gemm_rows, gt, options, {}, threads);
}

}  // namespace vprbench::pipeline
