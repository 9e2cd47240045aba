#include "vprbench/search/stream_search.h"

#include <algorithm>
#include <chrono>
#include <string>

#include "vprbench/core/error.h"
#include "vprbench/core/parallel.h"
#include "vprbench/search/streaming_ranker.h"

namespace vprbench {

namespace {

using StreamClock = std::chrono::steady_clock;

double stream_seconds_since(StreamClock::time_point start) {
  return std::chrono::duration<double>(StreamClock::now() - start).count();
}

// Up to 4096 queries a block, and about 8M scores (64 MB of doubles) held at once: large enough for GEMM to run
// at its full rate, small enough for a 10k x 1M search on a laptop.
constexpr std::size_t kStreamQueryBlock = 4096;
constexpr std::size_t kStreamBlockScores = std::size_t{8} << 20;
constexpr std::size_t kStreamMinRefBlock = 256;

}  // namespace

StreamSearchResult stream_search(BlockScorer& scorer, const GroundTruth& gt, std::size_t k,
                                 const StreamSearchOptions& options) {
  const auto start = StreamClock::now();
  const std::size_t num_queries = scorer.num_queries(), num_refs = scorer.num_refs();
  if (num_queries != gt.num_queries())
    throw Error("score matrix has " + std::to_string(num_queries) + " query rows but the ground truth has " +
                std::to_string(gt.num_queries()) + " queries");
  StreamingRanker ranker(gt, num_refs, k);
  const int threads = resolve_threads(options.threads);
  StreamSearchResult result;

  const std::size_t query_block =
      std::max<std::size_t>(1, options.query_block ? options.query_block : std::min(num_queries, kStreamQueryBlock));
  std::size_t ref_block = options.ref_block ? options.ref_block : scorer.preferred_ref_block();
  if (ref_block == 0) ref_block = std::max(kStreamMinRefBlock, kStreamBlockScores / query_block);
  ref_block = std::max<std::size_t>(1, std::min(ref_block, num_refs));
  result.query_block = query_block;
  result.ref_block = ref_block;
  // Every row whole in one block (a map of up to ref_block refs): each query's ground-truth scores are read off
  // its row before the row is ranked, the block's own values, so nothing is scored twice or patched.
  const bool whole_rows = ref_block >= num_refs;

  // Otherwise the ground-truth scores first, pair by pair. Where they may round differently from the blocks, the
  // blocks take them (patched below), so that no query is ever counted twice.
  const bool patch = !whole_rows && !scorer.pair_scores_exact();
  std::vector<std::vector<double>> pair_scores(patch ? num_queries : 0);
  if (!whole_rows)
    parallel_for_index(num_queries, threads, [&](std::size_t q) {
      const std::vector<int>& refs = ranker.gt_refs(q);
      if (refs.empty()) return;
      std::vector<double> guesses(refs.size());
      scorer.score_pairs(q, refs, guesses.data());
      ranker.set_guesses(q, guesses);
      if (patch) pair_scores[q] = std::move(guesses);
    });
  const auto guess_from_row = [&](std::size_t q, const double* row) {
    const std::vector<int>& refs = ranker.gt_refs(q);
    if (!whole_rows || refs.empty()) return;
    std::vector<double> guesses(refs.size());
    for (std::size_t i = 0; i < refs.size(); ++i) guesses[i] = row[static_cast<std::size_t>(refs[i])];
    ranker.set_guesses(q, guesses);
  };
  // Query q's row segment [r0, r0 + width) with its ground-truth pairs set to score_pairs' values.
  const auto patch_row = [&](std::size_t q, std::size_t r0, std::size_t width, double* row) {
    if (!patch) return;
    const std::vector<int>& refs = ranker.gt_refs(q);
    for (auto it = std::lower_bound(refs.begin(), refs.end(), static_cast<int>(r0));
         it != refs.end() && static_cast<std::size_t>(*it) < r0 + width; ++it)
      row[static_cast<std::size_t>(*it) - r0] = pair_scores[q][static_cast<std::size_t>(it - refs.begin())];
  };

  std::vector<double> block(num_refs == 0 ? 0 : query_block * ref_block);

  // One query block against every ref block. `only` (sorted) restricts the ranking to some of its queries (a
  // recount); the blocks are scored exactly as in the first pass, so that they hold the same values.
  const auto pass = [&](std::size_t q0, std::size_t q1, const std::vector<std::size_t>* only) {
    for (std::size_t r0 = 0; r0 < num_refs; r0 += ref_block) {
      const std::size_t r1 = std::min(num_refs, r0 + ref_block), width = r1 - r0;
      const auto t0 = StreamClock::now();
      scorer.score_block(q0, q1, r0, r1, block.data(), width);
      result.kernel_s += stream_seconds_since(t0);
      const auto t1 = StreamClock::now();
      if (only) {
        for (const std::size_t q : *only) {
          patch_row(q, r0, width, block.data() + (q - q0) * width);
          ranker.add(q, r0, block.data() + (q - q0) * width, width);
        }
      } else {
        parallel_for_index(q1 - q0, threads, [&](std::size_t i) {
          guess_from_row(q0 + i, block.data() + i * width);
          patch_row(q0 + i, r0, width, block.data() + i * width);
          ranker.add(q0 + i, r0, block.data() + i * width, width);
        });
      }
      result.rank_s += stream_seconds_since(t1);
      if (!only && options.on_block) options.on_block(q0, q1, r0, r1, block.data(), width);
    }
  };
  for (std::size_t q0 = 0; q0 < num_queries; q0 += query_block) {
    const std::size_t q1 = std::min(num_queries, q0 + query_block);
    pass(q0, q1, nullptr);
    if (options.on_queries_done) options.on_queries_done(q1);
  }

  // Queries whose guessed ground-truth score was not the streamed one: counted again against the streamed one.
  const std::vector<std::size_t> recount = ranker.queries_to_recount();
  result.recounted = recount.size();
  for (std::size_t i = 0; i < recount.size();) {
    const std::size_t q0 = recount[i] / query_block * query_block, q1 = std::min(num_queries, q0 + query_block);
    std::vector<std::size_t> only;
    for (; i < recount.size() && recount[i] < q1; ++i) {
      ranker.begin_recount(recount[i]);
      only.push_back(recount[i]);
    }
    pass(q0, q1, &only);
  }
  result.rankings = ranker.finish();
  result.wall_s = stream_seconds_since(start);
  return result;
}

}  // namespace vprbench
