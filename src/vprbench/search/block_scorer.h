#pragma once
// A source of similarity scores that can be asked for any block of queries x refs, so that a search never holds
// the full Q x R matrix (docs/search.md). Techniques make one from their descriptors; a matrix loaded whole
// (precomputed scores) is one too (MatrixScorer).
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/search/score_matrix.h"

namespace vprbench {

// How a scorer measured t_m (BlockScorer::match_s_per_pair_after_search).
struct MatchTimeMeasurement {
  double seconds_per_pair = 0;
  bool from_search_rows = false;  // every query's row as the search computed it; else queries timed apart
  std::size_t queries = 0;        // the queries averaged when from_search_rows
};

class BlockScorer {
 public:
  virtual ~BlockScorer() = default;
  virtual std::size_t num_queries() const = 0;
  virtual std::size_t num_refs() const = 0;
  // Scores queries [q0, q1) against refs [r0, r1) into out, row-major with row stride `ld` (>= r1 - r0). May use
  // several threads itself (BLAS, match_all); called from one thread at a time. The same call must give the same
  // values every time (the streaming ranker's recount relies on it).
  virtual void score_block(std::size_t q0, std::size_t q1, std::size_t r0, std::size_t r1, double* out,
                           std::size_t ld) = 0;
  // Scores query q against the listed refs into out[0..refs.size()): the scores of the ground-truth pairs, which
  // the ranker needs before the stream reaches them. Called from several threads at once.
  virtual void score_pairs(std::size_t q, const std::vector<int>& refs, double* out) const = 0;
  // True when score_pairs gives exactly score_block's values. Otherwise (a GEMM rounds a lone pair differently
  // from a block) the search takes score_pairs' value for every ground-truth pair of a block, so that the ranks
  // are exact for the scores it reports; the two differ by float rounding only.
  virtual bool pair_scores_exact() const { return false; }
  // Whether this scorer gives t_m itself after the search (match_s_per_pair_after_search); its technique then
  // times no query apart before the search.
  virtual bool measures_match_time() const { return false; }
  // t_m in seconds per pair, the original's way: one query against the whole map on one thread, divided by R,
  // averaged over queries. Taken from the search's own rows where its kernel timed every query's whole row, else
  // timed now. Nothing for a scorer that does not measure it. Called after the search.
  virtual std::optional<MatchTimeMeasurement> match_s_per_pair_after_search() { return std::nullopt; }
  // The dense descriptors behind the scores, for a search that builds an index on them (Faiss); null for every
  // scorer that has none (image techniques' own matching, a matrix).
  virtual const class DenseScorer* dense() const { return nullptr; }
  // The query and ref block sizes this scorer works best with (0 = no preference).
  virtual std::size_t preferred_ref_block() const { return 0; }
  // Seconds spent in the scoring kernel itself so far (GEMM, match_all), for the phase times.
  double kernel_seconds() const { return kernel_s_; }

 protected:
  double kernel_s_ = 0;
};

// A score matrix already in memory, handed out in blocks.
class MatrixScorer : public BlockScorer {
 public:
  // Hands out `scores`, which must outlive the scorer.
  explicit MatrixScorer(const ScoreMatrix& scores) : scores_(&scores) {}
  // Holds the matrix itself (a technique's output: precomputed scores read whole).
  explicit MatrixScorer(ScoreMatrix&& scores) : owned_(std::move(scores)), scores_(&*owned_) {}
  MatrixScorer(const MatrixScorer&) = delete;
  MatrixScorer& operator=(const MatrixScorer&) = delete;
  std::size_t num_queries() const override { return scores_->rows; }
  std::size_t num_refs() const override { return scores_->cols; }
  void score_block(std::size_t q0, std::size_t q1, std::size_t r0, std::size_t r1, double* out,
                   std::size_t ld) override;
  void score_pairs(std::size_t q, const std::vector<int>& refs, double* out) const override;
  bool pair_scores_exact() const override { return true; }
  const ScoreMatrix& matrix() const { return *scores_; }

 private:
  std::optional<ScoreMatrix> owned_;
  const ScoreMatrix* scores_;
};

}  // namespace vprbench
