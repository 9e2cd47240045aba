#pragma once
// Metrics of arrays handed over by a caller rather than read from a dataset folder: the Python module's
// vprbench.evaluate (a score matrix) and vprbench.evaluate_descriptors (query and ref descriptors). The ranking
// and the metrics are evaluate_one's: the same rank_queries, the same soft-ground-truth move, the same
// compute_metrics, so the numbers equal the CLI's on the same data.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "vprbench/core/timing.h"
#include "vprbench/dataset/ground_truth.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/search/query_ranking.h"
#include "vprbench/search/score_matrix.h"
#include "vprbench/search/search_backend.h"

namespace vprbench::pipeline {

// Fills `block` (block.rows x block.cols, already sized) with the score rows first_row .. first_row+block.rows-1.
// Called on several threads at once with disjoint blocks.
using ScoreRowSource = std::function<void(std::size_t first_row, ScoreMatrix& block)>;

struct ArrayEvaluation {
  Metrics metrics;
  std::vector<QueryRanking> rankings;
};

// Evaluates a rows x cols score matrix that `source` hands over a block of rows at a time, so that the caller's
// matrix (any float type, either order, memory-mapped) is never converted whole: only `threads` blocks of rows
// in float64 exist at once. `gt` has `rows` rows with refs in 0..cols-1 (the caller checks). Timing is what the
// caller knows (usually nothing: t_e, t_m and the metrics that need them are then undefined).
ArrayEvaluation evaluate_score_rows(std::size_t rows, std::size_t cols, const ScoreRowSource& source,
                                    const GroundTruth& gt, const MetricsOptions& options,
                                    const TechniqueTiming& timing = {}, int threads = 0);

// A descriptor matrix as doubles, row-major (rows x dims).
struct DescriptorRows {
  std::vector<double> values;
  std::size_t rows = 0, dims = 0;
};

enum class DescriptorSimilarity { kCosine, kDot };

// "cosine" / "dot"; throws vprbench::Error naming `option` and the accepted values otherwise.
DescriptorSimilarity descriptor_similarity_from(const std::string& text, const std::string& option);
// "exact" or "faiss:FACTORY[;KEY=VALUE]..." as eval's --search takes it (docs/search.md); throws vprbench::Error
// naming `option` otherwise.
SearchBackend descriptor_search_from(const std::string& text, const std::string& option);

// THE descriptor search of the array interface. Exact (cosine: rows normalised in float64, a zero row scores NaN
// against everything; dot: as given): one float64 GEMM per block of queries into that block's score rows, which
// are ranked at once (no Q x R matrix). A Faiss backend: eval's --search faiss:... (search/faiss_search.h) on the
// descriptors as float32, trained on the refs; its top K only, so mAP is undefined and a ground-truth ref outside
// the top K has rank K, as in eval (docs/search.md). Throws vprbench::Error on mismatched dims or a non-finite
// descriptor, naming `query_name` / `ref_name`, and for a Faiss search with soft ground truth.
ArrayEvaluation evaluate_descriptor_rows(DescriptorRows query, const std::string& query_name, DescriptorRows ref,
                                         const std::string& ref_name, const GroundTruth& gt,
                                         DescriptorSimilarity similarity, const SearchBackend& search,
                                         const MetricsOptions& options, int threads = 0);

}  // namespace vprbench::pipeline
