#include "vprbench/search/streaming_ranker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "vprbench/core/error.h"

namespace vprbench {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// rank_queries' order among finite scores: higher first, then lower index.
template <typename C>
bool stream_ranks_before(const C& a, const C& b) {
  return a.score > b.score || (a.score == b.score && a.ref < b.ref);
}

// Two scores rank the same way against every other score: equal, or both non-finite (which rank by index).
bool stream_same_rank_key(double a, double b) { return a == b || (!std::isfinite(a) && !std::isfinite(b)); }

}  // namespace

StreamingRanker::StreamingRanker(const GroundTruth& gt, std::size_t num_refs, std::size_t k)
    : gt_(&gt), num_refs_(num_refs), k_(std::min(k, num_refs)), states_(gt.num_queries()) {
  for (std::size_t q = 0; q < states_.size(); ++q) {
    QueryState& s = states_[q];
    for (const int g : gt.refs[q])
      if (g < 0 || static_cast<std::size_t>(g) >= num_refs)
        throw Error("ground truth of query " + std::to_string(q) + " names ref " + std::to_string(g) +
                    ", outside the " + std::to_string(num_refs) + " references of the score matrix");
    s.gt = gt.refs[q];
    std::sort(s.gt.begin(), s.gt.end());
    s.gt.erase(std::unique(s.gt.begin(), s.gt.end()), s.gt.end());
    // Soft refs out of range are skipped, as move_soft_refs_to_bottom skips them.
    if (q < gt.soft_refs.size())
      for (const int r : gt.soft_refs[q])
        if (r >= 0 && static_cast<std::size_t>(r) < num_refs) s.soft.push_back(r);
    std::sort(s.soft.begin(), s.soft.end());
    s.soft.erase(std::unique(s.soft.begin(), s.soft.end()), s.soft.end());
    std::size_t i = 0, j = 0;
    while (i < s.gt.size() || j < s.soft.size()) {
      const int a = i < s.gt.size() ? s.gt[i] : std::numeric_limits<int>::max();
      const int b = j < s.soft.size() ? s.soft[j] : std::numeric_limits<int>::max();
      const int ref = std::min(a, b);
      s.special.push_back({ref, a == ref ? static_cast<int>(i++) : -1, b == ref ? static_cast<int>(j++) : -1});
    }
    // No guess: NaN, which the stream never counts against, so finish() asks for a recount of the query.
    s.guess.assign(s.gt.size(), std::numeric_limits<double>::quiet_NaN());
    s.min_guess = kInf;
    s.seen.assign(s.gt.size(), std::numeric_limits<double>::quiet_NaN());
    s.soft_score.assign(s.soft.size(), std::numeric_limits<double>::quiet_NaN());
    s.above.assign(s.gt.size(), 0);
    s.nonfinite_before.assign(s.gt.size(), 0);
    s.heap.reserve(k_);
  }
}

void StreamingRanker::set_guesses(std::size_t q, const std::vector<double>& scores) {
  QueryState& s = states_.at(q);
  if (scores.size() != s.gt.size())
    throw Error("streaming ranker: " + std::to_string(scores.size()) + " guesses for the " +
                std::to_string(s.gt.size()) + " ground-truth refs of query " + std::to_string(q));
  s.guess = scores;
  s.min_guess = kInf;
  for (const double g : s.guess)
    if (std::isfinite(g)) s.min_guess = std::min(s.min_guess, g);
}

void StreamingRanker::add_candidate(QueryState& s, int ref, double score) {
  const Candidate c{score, ref};
  if (s.top1_ref < 0 || stream_ranks_before(c, Candidate{s.top1_score, s.top1_ref})) {
    s.top1_ref = ref;
    s.top1_score = score;
  }
  if (k_ == 0) return;
  // The heap's front is its worst candidate: compare "ranks before" makes the largest the last-ranked.
  const auto before = [](const Candidate& a, const Candidate& b) { return stream_ranks_before(a, b); };
  if (s.heap.size() < k_) {
    s.heap.push_back(c);
    std::push_heap(s.heap.begin(), s.heap.end(), before);
  } else if (stream_ranks_before(c, s.heap.front())) {
    std::pop_heap(s.heap.begin(), s.heap.end(), before);
    s.heap.back() = c;
    std::push_heap(s.heap.begin(), s.heap.end(), before);
  }
}

void StreamingRanker::add_nonfinite(QueryState& s, int ref, double score) {
  ++(std::isnan(score) ? s.nan : s.inf);
  if (k_ == 0) return;
  const auto lower_index = [](const Candidate& a, const Candidate& b) { return a.ref < b.ref; };
  if (s.first_nonfinite.size() < k_) {
    s.first_nonfinite.push_back({score, ref});
    std::push_heap(s.first_nonfinite.begin(), s.first_nonfinite.end(), lower_index);
  } else if (ref < s.first_nonfinite.front().ref) {
    std::pop_heap(s.first_nonfinite.begin(), s.first_nonfinite.end(), lower_index);
    s.first_nonfinite.back() = {score, ref};
    std::push_heap(s.first_nonfinite.begin(), s.first_nonfinite.end(), lower_index);
  }
}

void StreamingRanker::add_special(QueryState& s, const Special& special, double score) {
  const bool finite = std::isfinite(score);
  if (finite) {
    s.row_min = s.any_finite ? std::min(s.row_min, score) : score;
    s.any_finite = true;
  }
  if (special.gt_index >= 0) s.seen[static_cast<std::size_t>(special.gt_index)] = score;
  if (special.soft_index >= 0) {
    s.soft_score[static_cast<std::size_t>(special.soft_index)] = score;
    if (!finite) ++(std::isnan(score) ? s.soft_nan : s.soft_inf);
    return;
  }
  // A ground-truth ref that is not soft competes for the top-K like any other.
  if (finite)
    add_candidate(s, special.ref, score);
  else
    add_nonfinite(s, special.ref, score);
}

void StreamingRanker::add(std::size_t q, std::size_t r0, const double* scores, std::size_t n) {
  QueryState& s = states_[q];
  if (r0 + n > num_refs_)
    throw Error("streaming ranker: refs " + std::to_string(r0) + ".." + std::to_string(r0 + n) + " of query " +
                std::to_string(q) + " are beyond the " + std::to_string(num_refs_) + " refs");
  auto sp = std::lower_bound(s.special.begin(), s.special.end(), static_cast<int>(r0),
                             [](const Special& a, int ref) { return a.ref < ref; });
  const std::size_t num_gt = s.gt.size();
  for (std::size_t i = 0; i < n; ++i) {
    const int r = static_cast<int>(r0 + i);
    const double score = scores[i];
    if (sp != s.special.end() && sp->ref == r) {
      if (!s.recounting) add_special(s, *sp, score);
      ++sp;
      continue;
    }
    if (std::isfinite(score)) {
      if (score >= s.min_guess)
        for (std::size_t g = 0; g < num_gt; ++g)
          if (score > s.guess[g] || (score == s.guess[g] && r < s.gt[g])) ++s.above[g];
      if (s.recounting) continue;
      ++s.finite_plain;
      s.row_min = s.any_finite ? std::min(s.row_min, score) : score;
      s.any_finite = true;
      // Most scores lose to the K-th best at once: the heap is touched only by a possible winner.
      if (s.top1_ref >= 0 && score < s.top1_score && (k_ == 0 || (s.heap.size() == k_ && score < s.heap.front().score)))
        continue;
      add_candidate(s, r, score);
    } else {
      for (std::size_t g = 0; g < num_gt; ++g)
        if (r < s.gt[g]) ++s.nonfinite_before[g];
      if (!s.recounting) add_nonfinite(s, r, score);
    }
  }
}

std::vector<std::size_t> StreamingRanker::queries_to_recount() const {
  std::vector<std::size_t> out;
  for (std::size_t q = 0; q < states_.size(); ++q) {
    const QueryState& s = states_[q];
    for (const Special& sp : s.special) {
      if (sp.gt_index < 0 || sp.soft_index >= 0) continue;  // a soft ref's rank needs no score of its own
      const auto g = static_cast<std::size_t>(sp.gt_index);
      if (!stream_same_rank_key(s.guess[g], s.seen[g])) {
        out.push_back(q);
        break;
      }
    }
  }
  return out;
}

void StreamingRanker::begin_recount(std::size_t q) {
  QueryState& s = states_.at(q);
  set_guesses(q, s.seen);
  std::fill(s.above.begin(), s.above.end(), 0);
  std::fill(s.nonfinite_before.begin(), s.nonfinite_before.end(), 0);
  s.recounting = true;
}

QueryRanking StreamingRanker::finish_query(QueryState& s, std::size_t q) const {
  QueryRanking ranking;
  // move_soft_refs_to_bottom gives every soft ref the double just below the row's smallest finite score
  // (rows without one are left alone): below every other finite score, above the non-finite ones, and equal
  // among themselves, so ordered by index. (When that smallest score is -DBL_MAX itself the soft refs tie with it
  // there; here they stay below: a row holding -DBL_MAX is not a similarity.)
  const bool soft_tier = s.any_finite && !s.soft.empty();
  const double bottom = !s.any_finite                                        ? 0.0
                        : s.row_min == std::numeric_limits<double>::lowest() ? s.row_min
                                                                             : std::nextafter(s.row_min, -kInf);
  ranking.num_nan = s.nan + (s.any_finite ? 0 : s.soft_nan);
  ranking.num_infinite = s.inf + (s.any_finite ? 0 : s.soft_inf);

  if (s.top1_ref >= 0) {
    ranking.top1_ref = s.top1_ref;
    ranking.top1_score = s.top1_score;
  } else if (soft_tier) {
    ranking.top1_ref = s.soft.front();
    ranking.top1_score = bottom;
  } else {
    ranking.top1_score = -kInf;
  }

  // Top-K: the finite refs best first, then the soft refs by index, then the non-finite ones by index.
  std::sort(s.heap.begin(), s.heap.end(),
            [](const Candidate& a, const Candidate& b) { return stream_ranks_before(a, b); });
  std::vector<Candidate> tail;  // below the finite refs
  if (soft_tier) {
    for (const int r : s.soft) tail.push_back({bottom, r});
    std::sort(s.first_nonfinite.begin(), s.first_nonfinite.end(),
              [](const Candidate& a, const Candidate& b) { return a.ref < b.ref; });
    tail.insert(tail.end(), s.first_nonfinite.begin(), s.first_nonfinite.end());
  } else {
    // No soft tier: the soft refs (all non-finite here, or none) join the non-finite ones by index.
    tail = s.first_nonfinite;
    for (std::size_t j = 0; j < s.soft.size(); ++j) tail.push_back({s.soft_score[j], s.soft[j]});
    std::sort(tail.begin(), tail.end(), [](const Candidate& a, const Candidate& b) { return a.ref < b.ref; });
  }
  for (const Candidate& c : s.heap) {
    if (ranking.top_refs.size() == k_) break;
    ranking.top_refs.push_back(c.ref);
    ranking.top_scores.push_back(c.score);
  }
  for (const Candidate& c : tail) {
    if (ranking.top_refs.size() == k_) break;
    ranking.top_refs.push_back(c.ref);
    ranking.top_scores.push_back(c.score);
  }

  // Ranks of the ground-truth refs. Tier 0: finite and not soft; 1: soft (in a row with a finite score);
  // 2: the rest (non-finite). The stream counted the refs outside `special`; the special refs are compared
  // here, with the scores the stream saw.
  const auto tier_of = [&](const Special& sp) {
    if (sp.soft_index >= 0 && soft_tier) return 1;
    if (sp.gt_index >= 0 && std::isfinite(s.seen[static_cast<std::size_t>(sp.gt_index)])) return 0;
    return 2;  // non-finite (a soft ref in a row without a finite score is non-finite itself)
  };
  const auto score_of = [&](const Special& sp) {
    return sp.gt_index >= 0 ? s.seen[static_cast<std::size_t>(sp.gt_index)]
                            : s.soft_score[static_cast<std::size_t>(sp.soft_index)];
  };
  std::vector<std::size_t> rank_of_gt(s.gt.size(), 0);
  for (const Special& g : s.special) {
    if (g.gt_index < 0) continue;
    const auto gi = static_cast<std::size_t>(g.gt_index);
    const int tier = tier_of(g);
    std::size_t rank = 0;
    if (!s.any_finite) {
      rank = static_cast<std::size_t>(g.ref);  // nothing finite: every ref ranks by index
    } else if (tier == 0) {
      rank = s.above[gi];
      const double sg = s.seen[gi];
      for (const Special& u : s.special)
        if (u.ref != g.ref && tier_of(u) == 0) {
          const double su = score_of(u);
          rank += su > sg || (su == sg && u.ref < g.ref);
        }
    } else {
      rank = s.finite_plain;
      if (tier == 2) rank += s.nonfinite_before[gi];
      for (const Special& u : s.special) {
        if (u.ref == g.ref) continue;
        const int tu = tier_of(u);
        rank += tu < tier || (tu == tier && u.ref < g.ref);
      }
    }
    rank_of_gt[gi] = rank;
  }
  // One rank per entry of the query's list, duplicates included, sorted (as rank_queries gives them).
  for (const int g : gt_->refs[q]) {
    const auto it = std::lower_bound(s.gt.begin(), s.gt.end(), g);
    ranking.gt_ranks.push_back(rank_of_gt[static_cast<std::size_t>(it - s.gt.begin())]);
  }
  std::sort(ranking.gt_ranks.begin(), ranking.gt_ranks.end());
  return ranking;
}

std::vector<QueryRanking> StreamingRanker::finish() {
  std::vector<QueryRanking> out;
  out.reserve(states_.size());
  for (std::size_t q = 0; q < states_.size(); ++q) out.push_back(finish_query(states_[q], q));
  return out;
}

}  // namespace vprbench
