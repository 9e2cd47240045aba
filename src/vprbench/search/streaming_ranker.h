#pragma once
// Per-query rankings built from score blocks, so that no full Q x R matrix is needed (docs/search.md). The
// result equals rank_queries on the matrix the blocks make up, with move_soft_refs_to_bottom applied first
// where the ground truth has soft refs, field for field (ties, NaN and infinity included).
#include <cstddef>
#include <vector>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/search/query_ranking.h"

namespace vprbench {

// Keeps per query only what QueryRanking needs: the K best refs, the best one, the non-finite counts, the row's
// smallest finite score (for soft refs), and for each ground-truth ref g a count of the refs that rank before
// it. That count needs g's score before the refs are seen, so the caller first gives a guess of each
// ground-truth score (set_guesses); the stream then records g's real score, and finish() names the queries
// whose guess was not what the stream gave (a kernel that rounds differently for a lone pair): those are fed
// again (begin_recount, then add the same rows), counting against the real scores.
class StreamingRanker {
 public:
  // `gt` must outlive the ranker; its soft_refs (if any) are ranked as move_soft_refs_to_bottom leaves them.
  StreamingRanker(const GroundTruth& gt, std::size_t num_refs, std::size_t k);

  // The distinct ground-truth refs of query q, ascending: what set_guesses takes scores of.
  const std::vector<int>& gt_refs(std::size_t q) const { return states_[q].gt; }
  // Guessed scores of gt_refs(q), aligned. Before any add() of q.
  void set_guesses(std::size_t q, const std::vector<double>& scores);

  // Scores of query q against refs [r0, r0 + n). Every ref of every query must be added exactly once (in any
  // order of segments). Calls for different queries may run at once; calls for one query may not.
  void add(std::size_t q, std::size_t r0, const double* scores, std::size_t n);

  // Queries whose guesses differed from the streamed scores (compared as rankings compare them: equal, or both
  // non-finite). Empty in the usual case.
  std::vector<std::size_t> queries_to_recount() const;
  // Prepares query q for a second pass: its counts restart against the scores the first pass saw; the top-K
  // and the counts of NaN are kept. Then add() every ref of q again.
  void begin_recount(std::size_t q);

  // The rankings, as rank_queries gives them. Call once, after every add (and any recount).
  std::vector<QueryRanking> finish();

 private:
  struct Candidate {
    double score;
    int ref;
  };
  // A ref the stream sets aside: a ground-truth ref (index into gt, else -1) and/or a soft ref (index into soft).
  struct Special {
    int ref;
    int gt_index;
    int soft_index;
  };
  struct QueryState {
    std::vector<int> gt;                        // distinct ground-truth refs, ascending
    std::vector<int> soft;                      // distinct in-range soft refs, ascending (may be ground truth)
    std::vector<Special> special;               // gt and soft merged, ascending by ref
    std::vector<double> guess;                  // aligned with gt
    double min_guess = 0;                       // smallest finite guess (+inf when none)
    std::vector<double> seen;                   // the streamed score of each gt ref
    std::vector<double> soft_score;             // the streamed score of each soft ref
    std::vector<std::size_t> above;             // per gt: refs outside `special`, finite, ranking before its guess
    std::vector<std::size_t> nonfinite_before;  // per gt: refs outside `special`, non-finite, lower index
    std::vector<Candidate> heap;                // the K best finite refs outside `soft`, worst at the front
    std::vector<Candidate> first_nonfinite;     // the K lowest-index non-finite refs outside `soft` (a heap)
    int top1_ref = -1;                          // the best finite ref outside `soft`
    double top1_score = 0;
    std::size_t finite_plain = 0;  // finite refs outside `special`
    std::size_t nan = 0, inf = 0;  // outside `soft`
    std::size_t soft_nan = 0, soft_inf = 0;
    bool any_finite = false;  // anywhere in the row, soft refs included
    double row_min = 0;       // smallest finite score of the row, soft refs included
    bool recounting = false;
  };
  void add_special(QueryState& s, const Special& special, double score);
  void add_candidate(QueryState& s, int ref, double score);
  void add_nonfinite(QueryState& s, int ref, double score);
  QueryRanking finish_query(QueryState& s, std::size_t q) const;

  const GroundTruth* gt_;
  std::size_t num_refs_, k_;
  std::vector<QueryState> states_;
};

}  // namespace vprbench
