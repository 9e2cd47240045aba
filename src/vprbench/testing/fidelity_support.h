#pragma once
// Test-only helpers for the fidelity tests of image techniques against reference score matrices
// (the original code run today, the authors' precomputed files). Header-only; not part of the library.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/dataset/dataset.h"
#include "vprbench/io/npy.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/search/query_ranking.h"
#include "vprbench/technique/technique.h"
#include "vprbench/testing/technique_scores.h"

namespace vprbench::testing {

struct MatrixAgreement {
  double max_diff = 0;         // largest |ours - theirs| over all pairs
  std::size_t top1_equal = 0;  // queries whose first best ref (numpy argmax) is the same in both
};

// `theirs` is row-major with the same shape as `ours`.
inline MatrixAgreement compare_scores(const ScoreMatrix& ours, const std::vector<double>& theirs) {
  MatrixAgreement agreement;
  for (std::size_t q = 0; q < ours.rows; ++q) {
    const double* t = theirs.data() + q * ours.cols;
    std::size_t best_ours = 0, best_theirs = 0;
    for (std::size_t r = 0; r < ours.cols; ++r) {
      agreement.max_diff = std::max(agreement.max_diff, std::fabs(ours.at(q, r) - t[r]));
      if (ours.at(q, r) > ours.at(q, best_ours)) best_ours = r;
      if (t[r] > t[best_theirs]) best_theirs = r;
    }
    agreement.top1_equal += best_ours == best_theirs;
  }
  return agreement;
}

// AUC-PR of a technique's scores on a dataset under the vprbench protocol.
inline MetricValue vprbench_auc_pr(const ScoredOutput& out, const Dataset& dataset) {
  MetricsOptions options;
  options.protocol = Protocol::kVprBench;
  const auto rankings = rank_queries(out.scores, dataset.ground_truth, 20);
  return compute_metrics(rankings, dataset.ground_truth, out.scores.cols, out.timing, options).auc_pr;
}

// Prints (does not assert) the distance to an older reference matrix when the file exists.
inline void report_distance(const std::string& label, const ScoreMatrix& ours, const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return;
  const auto agreement = compare_scores(ours, read_npy(file).to_doubles());
  std::printf("[ %s ] corridor vs the authors' precomputed matrix: max |diff| %.3g, top-1 equal %zu/%zu\n",
              label.c_str(), agreement.max_diff, agreement.top1_equal, ours.rows);
}

}  // namespace vprbench::testing
