#include "vprbench/metrics/roc.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "vprbench/metrics/numeric.h"
#include "vprbench/metrics/threshold_sweep.h"

namespace vprbench::metrics_detail {

namespace {

// scikit-learn 1.2.1 roc_curve(drop_intermediate=True): drop points collinear with both neighbours,
// which roc_auc_score's area also uses.
void drop_intermediate(ThresholdSweep& sweep) {
  if (sweep.size() <= 2) return;
  ThresholdSweep kept;
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    const bool corner = i == 0 || i + 1 == sweep.size() || sweep.fp[i + 1] + sweep.fp[i - 1] != 2 * sweep.fp[i] ||
                        sweep.tp[i + 1] + sweep.tp[i - 1] != 2 * sweep.tp[i];
    if (!corner) continue;
    kept.thresholds.push_back(sweep.thresholds[i]);
    kept.tp.push_back(sweep.tp[i]);
    kept.fp.push_back(sweep.fp[i]);
  }
  sweep = std::move(kept);
}

// The curve from (0, 0) through every threshold; `first_threshold` labels the (0, 0) point.
RocSummary curve_and_area(const ThresholdSweep& sweep, double positives, double negatives, double first_threshold) {
  RocSummary s;
  s.curve.x.push_back(0.0);
  s.curve.y.push_back(0.0);
  s.curve.thresholds.push_back(first_threshold);
  for (std::size_t k = 0; k < sweep.size(); ++k) {
    s.curve.x.push_back(static_cast<double>(sweep.fp[k]) / negatives);
    s.curve.y.push_back(static_cast<double>(sweep.tp[k]) / positives);
    s.curve.thresholds.push_back(sweep.thresholds[k]);
  }
  s.auc = MetricValue::of(sklearn_auc(s.curve.x, s.curve.y));
  return s;
}

// roc_auc_score(m, score) as the original calls it, including its early return of -1.
RocSummary vprbench_roc(std::span<const QueryOutcome> queries) {
  std::vector<Side> sides;
  std::size_t positives = 0;
  for (const auto& q : queries) {
    sides.push_back(q.correct ? Side::kPositive : Side::kNegative);
    positives += q.correct ? 1 : 0;
  }
  if (positives == queries.size()) {
    RocSummary s;
    s.auc = MetricValue::of(-1.0);
    s.note =
        "auc_roc = -1: every top-1 is correct, so there is no negative; the original code returns -1 "
        "for this case (the standard protocol reports it as undefined)";
    return s;
  }
  if (positives == 0) {
    RocSummary s;
    s.auc =
        MetricValue::undefined("no query's top-1 is correct: one class only (the original crashes in roc_auc_score)");
    return s;
  }
  ThresholdSweep sweep = sweep_thresholds(queries, sides);
  drop_intermediate(sweep);
  return curve_and_area(sweep, static_cast<double>(positives), static_cast<double>(queries.size() - positives),
                        sweep.thresholds.front() + 1);
}

// Standard: TPR = correct top-1 detections / queries that have a match; FPR = detections among true
// negatives / true negatives. A wrong top-1 on a query that has a match is never a true detection (it is a
// miss at every threshold) and is not a negative either, so it is left out of the sweep.
RocSummary standard_roc(std::span<const QueryOutcome> queries) {
  std::vector<Side> sides;
  std::size_t with_match = 0, true_negatives = 0;
  for (const auto& q : queries) {
    with_match += q.has_match ? 1 : 0;
    true_negatives += q.has_match ? 0 : 1;
    sides.push_back(q.correct ? Side::kPositive : (q.has_match ? Side::kExcluded : Side::kNegative));
  }
  RocSummary s;
  if (true_negatives == 0) {
    s.auc = MetricValue::undefined("no true negatives in the ground truth: the false-positive rate has no denominator");
    return s;
  }
  if (with_match == 0) {
    s.auc = MetricValue::undefined("no query has a match in the map: the true-positive rate has no denominator");
    return s;
  }
  const ThresholdSweep sweep = sweep_thresholds(queries, sides);
  return curve_and_area(sweep, static_cast<double>(with_match), static_cast<double>(true_negatives),
                        std::numeric_limits<double>::infinity());
}

}  // namespace

RocSummary compute_roc(std::span<const QueryOutcome> queries, Protocol protocol) {
  if (queries.empty()) {
    RocSummary s;
    s.auc = MetricValue::undefined("no queries");
    return s;
  }
  return protocol == Protocol::kVprBench ? vprbench_roc(queries) : standard_roc(queries);
}

}  // namespace vprbench::metrics_detail
