#pragma once
// Soft ground truth (VPR_Tutorial): refs that are near a query's place but not its positives count neither as
// correct nor as wrong. VPR_Tutorial's createPR sets their similarity to the minimum so that they are never
// retrieved; this does the same before ranking.
#include <cstddef>
#include <vector>

#include "vprbench/search/score_matrix.h"

namespace vprbench {

// For each row q, sets the scores of soft_refs[q] just below the row's smallest finite score (the next double
// below it: finite, so never reported as non-finite, and below every other finite score of the row). Rows
// without a finite score are left alone. Returns how many scores were moved. soft_refs may be empty (no soft
// ground truth); otherwise it has one row per score row and indices in 0..cols-1.
std::size_t move_soft_refs_to_bottom(ScoreMatrix& scores, const std::vector<std::vector<int>>& soft_refs);

}  // namespace vprbench
