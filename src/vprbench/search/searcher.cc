#include "vprbench/search/searcher.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "vprbench/core/error.h"
#include "vprbench/core/phase_log.h"
#include "vprbench/core/stderr_lock.h"
#include "vprbench/search/dense_scorer.h"
#include "vprbench/search/faiss_search.h"
#include "vprbench/search/sgemm_reference.h"
#include "vprbench/search/stream_search.h"

namespace vprbench {

namespace {

// With VPRBENCH_PHASES: the search's kernel and ranking times, and for a dense inner-product search its GEMM rate
// against an sgemm measured in this process (bench/scale_search.py reads these lines).
void log_exact_search_phases(const BlockScorer& scorer, const StreamSearchResult& searched) {
  if (!phase_log_enabled()) return;
  log_phase("search kernel", searched.kernel_s);
  log_phase("search ranking", searched.rank_s);
  log_phase("search (all)", searched.wall_s);
  const DenseScorer* dense = scorer.dense();
  if (!dense || !is_inner_product(dense->similarity()) || searched.kernel_s <= 0) return;
  const double flops = 2.0 * static_cast<double>(dense->num_queries()) * static_cast<double>(dense->num_refs()) *
                       static_cast<double>(dense->queries().dims);
  // Measured once per process (about half a second), so every dense search of a run is set against the same one.
  static const double reference = [] {
    const auto start = std::chrono::steady_clock::now();
    const double gflops = sgemm_reference_gflops();
    log_phase("sgemm reference (measuring only, not part of a run)",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return gflops;
  }();
  const double rate = flops / searched.kernel_s / 1e9;
  const std::lock_guard lock(stderr_mutex());
  std::fprintf(stderr,
               "vprbench rate: search GEMM %.1f GFLOP/s (%.0f GFLOP, float64 copy-out included) = %.0f%% of this "
               "binary's sgemm reference, %.1f GFLOP/s (best of 3 square 2048 sgemm)\n",
               rate, flops / 1e9, 100.0 * rate / reference, reference);
}

// Every score, by the scorer's own kernels, streamed in blocks (stream_search.h).
class ExactSearcher : public Searcher {
 public:
  std::string text() const override { return "exact"; }
  bool every_rank_known() const override { return true; }

  SearchOutcome search(BlockScorer& scorer, const GroundTruth& ground_truth,
                       const SearchRequest& request) const override {
    StreamSearchOptions stream;
    stream.threads = request.threads;
    stream.on_block = request.on_block;
    stream.on_queries_done = request.on_queries_done;
    const StreamSearchResult searched = [&] {
      const PhaseTimer phase("matching and ranking " + request.technique);
      return stream_search(scorer, ground_truth, request.keep, stream);
    }();
    log_exact_search_phases(scorer, searched);
    if (request.show_progress)
      std::fprintf(stderr, "%s: searched %zu x %zu in blocks of %zu x %zu: kernel %.2f s, ranking %.2f s, all %.2f s\n",
                   request.technique.c_str(), scorer.num_queries(), scorer.num_refs(), searched.query_block,
                   searched.ref_block, searched.kernel_s, searched.rank_s, searched.wall_s);
    SearchOutcome out;
    out.rankings = searched.rankings;
    out.wall_s = searched.wall_s;
    out.kernel_s = searched.kernel_s;
    return out;
  }
};

// The top K of a Faiss index trained on and filled with the map's dense descriptors (faiss_search.h). gt_ranks
// are known within the top K only (a rank beyond K is recorded as K: "K or later", which RecallRate@N for N <= K
// reads rightly); mAP, which needs every rank, is then undefined.
class FaissSearcher : public Searcher {
 public:
  explicit FaissSearcher(SearchBackend backend) : backend_(std::move(backend)) {}
  std::string text() const override { return backend_.text(); }
  bool every_rank_known() const override { return false; }

  SearchOutcome search(BlockScorer& scorer, const GroundTruth& ground_truth,
                       const SearchRequest& request) const override {
    const DenseScorer* dense = scorer.dense();
    if (!dense)
      throw Error("--search " + text() + ": technique '" + request.technique +
                  "' scores image pairs with its own matching, not by the dot product of one dense descriptor per "
                  "image that a Faiss index holds (those are cnn, torchscript and precomputed descriptors); use "
                  "--search exact");
    if (request.on_block) throw Error("--search " + text() + " returns the top K only; the scores need --search exact");
    if (!ground_truth.soft_refs.empty())
      throw Error("--search " + text() + ": dataset '" + request.dataset +
                  "' has soft ground truth, whose refs the exact search ranks last; a Faiss index would return them: "
                  "use --search exact");
    const auto start = std::chrono::steady_clock::now();
    FaissSearchResult found = faiss_search(*dense, ground_truth, request.keep, backend_, request.threads);
    SearchOutcome out;
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.facts.backend = "faiss";
    out.facts.factory = backend_.faiss_factory;
    out.facts.parameters = backend_.parameters;
    out.facts.metric = found.metric;
    out.facts.train_s = found.train_s;
    out.facts.add_s = found.add_s;
    out.facts.search_s = found.search_s;
    out.facts.top_k = std::min(request.keep, dense->num_refs());
    for (std::size_t q = 0; q < found.rankings.size(); ++q)
      found.rankings[q].gt_ranks.resize(ground_truth.refs[q].size(), out.facts.top_k);
    out.rankings = std::move(found.rankings);
    return out;
  }

 private:
  SearchBackend backend_;
};

}  // namespace

std::unique_ptr<Searcher> make_searcher(const SearchBackend& backend) {
  if (backend.exact()) return std::make_unique<ExactSearcher>();
  return std::make_unique<FaissSearcher>(backend);
}

}  // namespace vprbench
