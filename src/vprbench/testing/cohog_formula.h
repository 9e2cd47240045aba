#pragma once
// CoHOG's score pair by pair in float64, as the original's np.dot / np.max / np.sum over the normalised blocks:
// the oracle of the block matcher's and the shared-cell matcher's tests.
#include <algorithm>

#include "vprbench/technique/image_technique.h"

namespace vprbench::testing {

// sum_i w_i max_j <q_i, r_j> / sum_i w_i, rounded to float as the technique reports it.
inline double cohog_formula_score(const Descriptor& q, const Descriptor& r) {
  double num = 0, den = 0;
  for (int i = 0; i < q.values.rows; ++i) {
    double best = -1e300;
    for (int j = 0; j < r.values.rows; ++j) {
      double dot = 0;
      for (int k = 0; k < q.values.cols; ++k)
        dot += static_cast<double>(q.values.at<float>(i, k)) * r.values.at<float>(j, k);
      best = std::max(best, dot);
    }
    num += q.weights.at<float>(0, i) * best;
    den += q.weights.at<float>(0, i);
  }
  return static_cast<float>(num / den);
}

}  // namespace vprbench::testing
