#pragma once
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/core/protocol.h"
#include "vprbench/core/timing.h"
#include "vprbench/dataset/ground_truth.h"
#include "vprbench/search/query_ranking.h"

namespace vprbench {

// A metric that may be undefined for the data at hand (all queries right, no true negatives, R < N, ...).
struct MetricValue {
  std::optional<double> value;
  std::string undefined_reason;  // set when value is empty
  static MetricValue of(double v) { return {v, {}}; }
  static MetricValue undefined(std::string why) { return {std::nullopt, std::move(why)}; }
};

// A curve as parallel arrays (PR: x = recall, y = precision; ROC: x = FPR, y = TPR; thresholds aligned).
struct Curve {
  std::vector<double> x, y, thresholds;
};

struct MetricsOptions {
  Protocol protocol = Protocol::kStandard;
  std::vector<int> recall_at;  // empty = the protocol's default (standard 1..20, vprbench 1..19)
  double incoming_fps = 10.0;  // RMF: frame rate of the camera feed
};

struct Metrics {
  MetricValue auc_pr, auc_roc, accuracy;
  std::map<int, MetricValue> recall_at_n;
  MetricValue recall_at_100_precision, recall_at_95_precision, extended_precision, f1_max, map;
  MetricValue pcu;  // filled by compute_pcu once every technique of the run is known
  MetricValue rmf, tmf;
  Curve pr, roc;
  std::vector<int> tp_gaps;             // gaps (in frames) between consecutive correct queries
  std::map<int, int> tp_gap_histogram;  // gap -> count
  std::vector<bool> correct;            // per query: top-1 in the ground truth
  std::size_t num_queries = 0, num_true_negatives = 0;
  // Queries with any NaN or +-inf score, and how many such scores there are of each kind.
  std::size_t num_non_finite_queries = 0, num_nan_scores = 0, num_infinite_scores = 0;
  std::vector<std::string> notes;  // what the protocol did that a reader should know
};

// Computes every per-technique metric from per-query rankings (search/query_ranking.h).
Metrics compute_metrics(const std::vector<QueryRanking>& rankings, const GroundTruth& gt, std::size_t num_refs,
                        const TechniqueTiming& timing, const MetricsOptions& options);

// PCU = P@100%R * log10(max_t_e / t_e + 9), where max_t_e is the largest t_e of the run's techniques.
MetricValue compute_pcu(const MetricValue& accuracy, std::optional<double> encode_s,
                        std::optional<double> max_encode_s);

}  // namespace vprbench
