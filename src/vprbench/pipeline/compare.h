#pragma once
// `vprbench compare OUTDIR --a NAME --b NAME`: two techniques of a finished evaluation, on the same queries of
// one dataset, with the statistics of eval (analysis/run_statistics.h) recomputed from their per-query CSVs:
// each one's intervals, the paired bootstrap of every compared metric's difference and McNemar's exact test.
#include <filesystem>
#include <string>

#include "vprbench/analysis/run_statistics.h"
#include "vprbench/results/statistics_record.h"

namespace vprbench::pipeline {

struct CompareRequest {
  std::filesystem::path outdir;
  std::string a, b;     // technique names as in results.json
  std::string dataset;  // empty = the only dataset both ran on (an error when there are several)
  analysis::StatisticsOptions statistics;
};

struct CompareResult {
  std::string dataset;
  std::size_t queries = 0, block_length = 1, replicates = 0;
  std::uint64_t seed = 0;
  double confidence = 0.95;
  std::vector<results::MetricColumn> columns;  // the compared metrics, in table order
  results::MetricIntervals a_intervals, b_intervals;
  std::vector<double> a_values, b_values;  // per column, on all queries (NaN when undefined)
  analysis::PairComparison comparison;
};

// Throws vprbench::Error naming the folder, the technique or the file when a name is unknown, the two never ran
// on a common dataset, or a per-query CSV cannot serve.
CompareResult compare_techniques(const CompareRequest& request);

// The console text: one line of what was compared and how, the metric table, McNemar's line.
std::string compare_text(const CompareResult& result, const std::string& a, const std::string& b);

}  // namespace vprbench::pipeline
