#pragma once
// One search interface over every backend, as Faiss has Index (docs/search.md): `make_searcher` picks the
// exact streamed search or a Faiss index by the --search text alone. What the search did is returned as
// SearchFacts, which results.json records.
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/search/block_scorer.h"
#include "vprbench/search/query_ranking.h"
#include "vprbench/search/search_backend.h"

namespace vprbench {

// How a search was made (results.json's "search").
struct SearchFacts {
  std::string backend = "exact";                                // "exact" | "faiss"
  std::string factory;                                          // the Faiss index_factory string
  std::vector<std::pair<std::string, std::string>> parameters;  // search-time parameters (nprobe, efSearch), as given
  std::string metric;                                           // "inner product"
  std::optional<double> train_s, add_s, search_s;               // the index's phases
  std::size_t top_k = 0;  // refs Faiss returned per query: a ground-truth rank beyond it is unknown
  bool exact() const { return backend == "exact"; }
};

struct SearchRequest {
  std::size_t keep = 0;  // refs kept per query
  int threads = 0;       // 0 = all cores
  // For messages: the technique whose scores these are, and the dataset.
  std::string technique, dataset;
  bool show_progress = false;  // a line on stderr with the search's block sizes and times
  // Every block of the scores once (--save-scores, a kept matrix): only a search that scores every pair has them.
  std::function<void(std::size_t q0, std::size_t q1, std::size_t r0, std::size_t r1, const double* block,
                     std::size_t ld)>
      on_block;
  std::function<void(std::size_t done)> on_queries_done;  // queries done so far, for progress
};

struct SearchOutcome {
  std::vector<QueryRanking> rankings;
  SearchFacts facts;
  double wall_s = 0;    // the whole search
  double kernel_s = 0;  // in the scorer's kernel (exact: every pair scored; 0 for an index)
};

class Searcher {
 public:
  virtual ~Searcher() = default;
  // What --search takes: "exact", "faiss:IVF1024,Flat;nprobe=16".
  virtual std::string text() const = 0;
  // True when every ground-truth rank is known: every pair was scored (mAP computable, scores available block by
  // block, t_m from the kernel's time); false for an index.
  virtual bool every_rank_known() const = 0;
  // Ranks every query of `scorer`. Throws vprbench::Error with one line where the backend cannot serve the
  // scorer or the ground truth (an index needs dense descriptors, and cannot rank soft refs last).
  virtual SearchOutcome search(BlockScorer& scorer, const GroundTruth& ground_truth,
                               const SearchRequest& request) const = 0;
};

std::unique_ptr<Searcher> make_searcher(const SearchBackend& backend);

}  // namespace vprbench
