#pragma once
// The exact search: a BlockScorer's scores streamed in blocks through a StreamingRanker (docs/search.md).
#include <cstddef>
#include <functional>
#include <vector>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/search/block_scorer.h"
#include "vprbench/search/query_ranking.h"

namespace vprbench {

struct StreamSearchOptions {
  int threads = 0;  // for the ranking of each block (the scorer threads itself)
  // Scores held at once: one block of query_block x ref_block doubles. 0 = the defaults (docs/search.md).
  std::size_t query_block = 0, ref_block = 0;
  // Sees every block of the first pass once (to write --save-scores, or keep the matrix): queries [q0, q1) x
  // refs [r0, r1), row stride ld.
  std::function<void(std::size_t q0, std::size_t q1, std::size_t r0, std::size_t r1, const double* block,
                     std::size_t ld)>
      on_block;
  // Called after each query block with the number of queries done, for progress.
  std::function<void(std::size_t done)> on_queries_done;
};

struct StreamSearchResult {
  std::vector<QueryRanking> rankings;
  double kernel_s = 0;        // in the scorer's kernel
  double rank_s = 0;          // in the ranker (wall, over threads)
  double wall_s = 0;          // the whole search
  std::size_t recounted = 0;  // queries fed twice because a guessed ground-truth score differed
  std::size_t query_block = 0, ref_block = 0;
};

// Rankings of every query of `scorer` (ground truth `gt`, soft refs included, `k` best refs kept): equal to
// rank_queries on the full matrix (after move_soft_refs_to_bottom where gt has soft refs).
StreamSearchResult stream_search(BlockScorer& scorer, const GroundTruth& gt, std::size_t k,
                                 const StreamSearchOptions& options = {});

}  // namespace vprbench
