#pragma once
// What the statistics of an evaluation add to its results (docs/metrics.md, "Statistics"): per run, a bootstrap
// interval for each bootstrapped metric; per dataset, paired tests between every two techniques on the same
// queries (a paired bootstrap of each metric's difference, McNemar's exact test on top-1 correctness), with
// Holm-adjusted p-values over the pairs. Part of the run record (run_record.h); results.json carries it.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vprbench::results {

// The percentile interval of one metric, by its metric-table key (results/metric_table.h).
struct MetricInterval {
  double lower = 0.0, upper = 0.0;  // NaN (null in JSON) when no replicate was finite
  std::size_t replicates = 0;       // finite replicates used
};
using MetricIntervals = std::map<std::string, MetricInterval>;  // key -> interval

// A minus B on one metric, over the same resamples of the same queries.
struct PairedMetricTest {
  std::string a, b, metric;  // technique names of results.json, metric-table key
  double difference = 0.0;   // a - b on all queries
  double lower = 0.0, upper = 0.0, p_value = 1.0;
  double p_holm = 1.0;  // Holm-adjusted over the dataset's pairs for this metric
  std::size_t replicates = 0;
};

// McNemar's exact test on per-query top-1 correctness.
struct McNemarTest {
  std::string a, b;
  std::int64_t a_only = 0;  // queries A got right and B wrong
  std::int64_t b_only = 0;  // the reverse
  double p_value = 1.0, p_holm = 1.0;
};

struct DatasetStatistics {
  std::string dataset;
  std::size_t queries = 0;
  std::size_t block_length = 1;  // the block length used for this dataset
  std::vector<PairedMetricTest> paired;
  std::vector<McNemarTest> mcnemar;

  // The test of `a` against `b` on `metric` in either order (the difference then has a's sign as asked), or
  // nothing when there is none.
  std::optional<PairedMetricTest> find(const std::string& a, const std::string& b, const std::string& metric) const;
};

// How the statistics were made, and what they found per dataset.
struct StatisticsRecord {
  std::string method = "percentile bootstrap over queries";
  std::size_t replicates = 1000;
  std::uint64_t seed = 0;
  double confidence = 0.95;
  std::string block_length_rule;  // "auto: ceil(Q^(1/3))" or "fixed: L"
  std::vector<DatasetStatistics> datasets;

  const DatasetStatistics* find(const std::string& dataset) const;
};

}  // namespace vprbench::results
