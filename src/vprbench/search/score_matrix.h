#pragma once
#include <cstddef>
#include <vector>

namespace vprbench {

// A dense Q x R matrix of similarity scores, row-major, higher = more similar. (Distances are turned
// into similarities by the technique that produces them.) NaN marks a pair the technique could not
// score; +-inf is taken the same way. The metrics report such queries and rank those scores last.
struct ScoreMatrix {
  std::size_t rows = 0;
  std::size_t cols = 0;
  std::vector<double> values;

  ScoreMatrix() = default;
  ScoreMatrix(std::size_t r, std::size_t c) : rows(r), cols(c), values(r * c, 0.0) {}
  double* row(std::size_t q) { return values.data() + q * cols; }
  const double* row(std::size_t q) const { return values.data() + q * cols; }
  double& at(std::size_t q, std::size_t r) { return values[q * cols + r]; }
  double at(std::size_t q, std::size_t r) const { return values[q * cols + r]; }
};

}  // namespace vprbench
