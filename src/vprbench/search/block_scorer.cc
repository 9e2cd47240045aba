#include "vprbench/search/block_scorer.h"

#include <algorithm>

namespace vprbench {

void MatrixScorer::score_block(std::size_t q0, std::size_t q1, std::size_t r0, std::size_t r1, double* out,
                               std::size_t ld) {
  for (std::size_t q = q0; q < q1; ++q) std::copy(scores_->row(q) + r0, scores_->row(q) + r1, out + (q - q0) * ld);
}

void MatrixScorer::score_pairs(std::size_t q, const std::vector<int>& refs, double* out) const {
  for (std::size_t i = 0; i < refs.size(); ++i) out[i] = scores_->at(q, static_cast<std::size_t>(refs[i]));
}

}  // namespace vprbench
