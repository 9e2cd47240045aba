#include "vprbench/metrics/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "vprbench/core/error.h"
#include "vprbench/metrics/mean_average_precision.h"
#include "vprbench/metrics/pr_curve.h"
#include "vprbench/metrics/query_outcome.h"
#include "vprbench/metrics/recall_at_n.h"
#include "vprbench/metrics/rmf.h"
#include "vprbench/metrics/roc.h"
#include "vprbench/metrics/trajectory.h"

namespace vprbench {

using namespace metrics_detail;

namespace {

bool in_ground_truth(const std::vector<int>& refs, int ref) {
  return ref >= 0 && std::find(refs.begin(), refs.end(), ref) != refs.end();
}

MetricValue accuracy_of(const std::vector<QueryOutcome>& queries, Protocol protocol) {
  if (queries.empty()) return MetricValue::undefined("no queries");
  const auto correct = std::count_if(queries.begin(), queries.end(), [](const auto& q) { return q.correct; });
  // vprbench: sum(m) / Q. standard: correct top-1 over the queries that can be answered correctly.
  const auto denominator = protocol == Protocol::kVprBench ? static_cast<std::ptrdiff_t>(queries.size())
                                                           : std::count_if(queries.begin(), queries.end(),
                                                                           [](const auto& q) { return q.has_match; });
  if (denominator == 0) return MetricValue::undefined("no query has a match in the map");
  return MetricValue::of(static_cast<double>(correct) / static_cast<double>(denominator));
}

}  // namespace

namespace metrics_detail {

std::vector<QueryOutcome> query_outcomes(const std::vector<QueryRanking>& rankings, const GroundTruth& gt,
                                         std::size_t& no_answer) {
  std::vector<QueryOutcome> out(rankings.size());
  no_answer = 0;
  for (std::size_t q = 0; q < rankings.size(); ++q) {
    const auto& r = rankings[q];
    const bool answered = r.top1_ref >= 0 && std::isfinite(r.top1_score);
    no_answer += answered ? 0 : 1;
    out[q].confidence = answered ? r.top1_score : -std::numeric_limits<double>::infinity();
    out[q].correct = answered && in_ground_truth(gt.refs[q], r.top1_ref);
    out[q].has_match = !gt.refs[q].empty();
  }
  return out;
}

}  // namespace metrics_detail

Metrics compute_metrics(const std::vector<QueryRanking>& rankings, const GroundTruth& gt, std::size_t num_refs,
                        const TechniqueTiming& timing, const MetricsOptions& options) {
  if (rankings.size() != gt.num_queries())
    throw Error("metrics: " + std::to_string(rankings.size()) + " ranked queries but the ground truth has " +
                std::to_string(gt.num_queries()));
  const Protocol protocol = options.protocol;
  Metrics m;
  m.num_queries = rankings.size();
  std::size_t no_answer = 0;
  const auto queries = query_outcomes(rankings, gt, no_answer);
  for (const auto& q : queries) {
    m.correct.push_back(q.correct);
    m.num_true_negatives += q.has_match ? 0 : 1;
  }
  for (const auto& r : rankings) {
    m.num_non_finite_queries += r.num_non_finite() > 0 ? 1 : 0;
    m.num_nan_scores += r.num_nan;
    m.num_infinite_scores += r.num_infinite;
  }
  if (m.num_non_finite_queries > 0)
    m.notes.push_back(std::to_string(m.num_non_finite_queries) + " queries have non-finite scores (" +
                      std::to_string(m.num_nan_scores) + " NaN, " + std::to_string(m.num_infinite_scores) +
                      " infinite pairs): non-finite scores rank below every finite number, a query's top-1 is its "
                      "best finite score, and " +
                      std::to_string(no_answer) +
                      " queries without any finite score count as wrong with confidence -inf");
  else if (no_answer > 0)
    m.notes.push_back(std::to_string(no_answer) +
                      " queries have no top-1 answer: counted as wrong with confidence -inf");

  m.accuracy = accuracy_of(queries, protocol);

  PrSummary pr = compute_pr(queries, protocol);
  m.pr = std::move(pr.curve);
  m.auc_pr = pr.auc;
  m.recall_at_100_precision = pr.recall_at_100_precision;
  m.recall_at_95_precision = pr.recall_at_reduced_precision;
  m.extended_precision = pr.extended_precision;
  m.f1_max = pr.f1_max;

  RocSummary roc = compute_roc(queries, protocol);
  m.roc = std::move(roc.curve);
  m.auc_roc = roc.auc;
  if (!roc.note.empty()) m.notes.push_back(roc.note);

  const auto ns = options.recall_at.empty() ? default_recall_at(protocol) : options.recall_at;
  m.recall_at_n = compute_recall_at_n(rankings, gt, num_refs, ns, protocol);
  m.map = compute_map(rankings, gt);
  m.pcu = MetricValue::undefined("not computed yet: needs every technique of the run (compute_pcu)");

  const RmfSummary rmf = compute_rmf(m.correct, num_refs, timing, options.incoming_fps, protocol);
  m.rmf = rmf.rmf;
  m.tmf = rmf.tmf;

  TrajectorySummary trajectory = compute_tp_trajectory(m.correct, protocol);
  m.tp_gaps = std::move(trajectory.gaps);
  m.tp_gap_histogram = std::move(trajectory.histogram);
  if (!trajectory.note.empty()) m.notes.push_back(trajectory.note);
  return m;
}

}  // namespace vprbench
