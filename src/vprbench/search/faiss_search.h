#pragma once
// The top K of every query from a Faiss index trained on and filled with the map's descriptors (docs/search.md).
#include <cstddef>
#include <string>
#include <vector>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/search/dense_scorer.h"
#include "vprbench/search/query_ranking.h"
#include "vprbench/search/search_backend.h"

namespace vprbench {

struct FaissSearchResult {
  // top1, top_refs and top_scores as Faiss returns them (its scores: inner products). gt_ranks holds only the
  // ground-truth refs found in the top K (their positions there): a rank beyond K is unknown. So RecallRate@N
  // (N <= K) is exact for the index's answer, and a metric needing every rank (mAP) is not computed.
  std::vector<QueryRanking> rankings;
  std::string metric;  // "inner product"
  double train_s = 0, add_s = 0, search_s = 0;
};

// Only for inner-product similarities (dot, cosine: the scorer's rows are already normalised); throws
// vprbench::Error with one line for L1 (no Faiss index serves it), zero descriptors under cosine, a factory
// string or parameter that Faiss refuses.
FaissSearchResult faiss_search(const DenseScorer& dense, const GroundTruth& gt, std::size_t k,
                               const SearchBackend& backend, int threads);

}  // namespace vprbench
