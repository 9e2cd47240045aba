#include "vprbench/metrics/pr_curve.h"

#include <algorithm>
#include <vector>

#include "vprbench/metrics/numeric.h"
#include "vprbench/metrics/threshold_sweep.h"

namespace vprbench::metrics_detail {

namespace {

PrSummary all_undefined(const std::string& why) {
  PrSummary s;
  for (MetricValue* m :
       {&s.auc, &s.recall_at_100_precision, &s.recall_at_reduced_precision, &s.extended_precision, &s.f1_max})
    *m = MetricValue::undefined(why);
  return s;
}

double f1(double precision, double recall) {
  return precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0.0;
}

// Metrics shared by both protocols once the curve's real points (one per threshold) are known.
// `p0` is the precision at the highest threshold.
void read_off_curve(PrSummary& s, const std::vector<double>& recall, const std::vector<double>& precision, double p0,
                    double reduced_precision) {
  double r100 = 0.0, r_reduced = 0.0, best_f1 = 0.0;
  for (std::size_t i = 0; i < recall.size(); ++i) {
    if (precision[i] == 1.0) r100 = std::max(r100, recall[i]);
    if (precision[i] >= reduced_precision) r_reduced = std::max(r_reduced, recall[i]);
    best_f1 = std::max(best_f1, f1(precision[i], recall[i]));
  }
  // Precision 1 is only reachable from the top: once a false positive is in, it stays in.
  if (p0 < 1.0) r100 = 0.0;
  s.recall_at_100_precision = MetricValue::of(r100);
  s.recall_at_reduced_precision = MetricValue::of(r_reduced);
  s.extended_precision = MetricValue::of((p0 + r100) / 2);
  s.f1_max = MetricValue::of(best_f1);
}

std::vector<Side> top1_sides(std::span<const QueryOutcome> queries) {
  std::vector<Side> sides;
  sides.reserve(queries.size());
  for (const auto& q : queries) sides.push_back(q.correct ? Side::kPositive : Side::kNegative);
  return sides;
}

// scikit-learn 1.2.1 precision_recall_curve(m, score) + auc(recall, precision), as the original calls them:
// recall = TP / sum(m), points in increasing threshold order (every threshold kept, including those past
// full recall), then the point (recall 0, precision 1) that has no threshold.
PrSummary vprbench_pr(std::span<const QueryOutcome> queries, double reduced_precision) {
  const auto sides = top1_sides(queries);
  const ThresholdSweep sweep = sweep_thresholds(queries, sides);
  const double tp_total = static_cast<double>(sweep.tp.back());
  PrSummary s;
  std::vector<double> recall, precision;
  for (std::size_t k = sweep.size(); k-- > 0;) {
    const double tp = static_cast<double>(sweep.tp[k]);
    precision.push_back(tp / (tp + static_cast<double>(sweep.fp[k])));
    recall.push_back(tp / tp_total);
    s.curve.thresholds.push_back(sweep.thresholds[k]);
  }
  const double p0 = precision.back();  // the original's precision[-2]: highest threshold
  read_off_curve(s, recall, precision, p0, reduced_precision);
  precision.push_back(1.0);
  recall.push_back(0.0);
  s.auc = MetricValue::of(sklearn_auc(recall, precision));
  s.curve.x = std::move(recall);
  s.curve.y = std::move(precision);
  return s;
}

// Standard: recall = TP / (queries that have a match), points in decreasing threshold order, area as the
// step sum of precision over recall increments (no interpolation, no invented end point).
PrSummary standard_pr(std::span<const QueryOutcome> queries, std::size_t with_match, double reduced_precision) {
  const auto sides = top1_sides(queries);
  const ThresholdSweep sweep = sweep_thresholds(queries, sides);
  PrSummary s;
  std::vector<double> recall, precision;
  double area = 0.0, previous_recall = 0.0;
  for (std::size_t k = 0; k < sweep.size(); ++k) {
    const double tp = static_cast<double>(sweep.tp[k]);
    const double p = tp / (tp + static_cast<double>(sweep.fp[k]));
    const double r = tp / static_cast<double>(with_match);
    area += (r - previous_recall) * p;
    previous_recall = r;
    precision.push_back(p);
    recall.push_back(r);
  }
  read_off_curve(s, recall, precision, precision.front(), reduced_precision);
  s.auc = MetricValue::of(area);
  s.curve.x = std::move(recall);
  s.curve.y = std::move(precision);
  s.curve.thresholds = sweep.thresholds;
  return s;
}

}  // namespace

PrSummary compute_pr(std::span<const QueryOutcome> queries, Protocol protocol, double reduced_precision) {
  if (queries.empty()) return all_undefined("no queries");
  if (protocol == Protocol::kVprBench) {
    const bool any_correct = std::any_of(queries.begin(), queries.end(), [](const auto& q) { return q.correct; });
    if (!any_correct)
      return all_undefined(
          "no query's top-1 is correct: recall = TP / sum(m) has no denominator (the original crashes on this "
          "input)");
    return vprbench_pr(queries, reduced_precision);
  }
  const auto with_match = static_cast<std::size_t>(
      std::count_if(queries.begin(), queries.end(), [](const auto& q) { return q.has_match; }));
  if (with_match == 0) return all_undefined("no query has a match in the map (every query is a true negative)");
  return standard_pr(queries, with_match, reduced_precision);
}

}  // namespace vprbench::metrics_detail
