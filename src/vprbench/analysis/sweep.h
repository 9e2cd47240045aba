#pragma once
// The figures of a `vprbench sweep`, read from the eval's results (results.json) through the metric table
// (results/metric_table.h), never recomputed: per value AUC-PR, RecallRate@1, descriptor size, t_e and t_m.
#include <string>
#include <vector>

#include "vprbench/results/run_record.h"
#include "vprbench/results/sweep_record.h"

namespace vprbench::analysis {

// One point: `values` as given, the rest from `run` (the values of `metrics` through the metric table).
results::SweepPoint sweep_point_of(const results::RunRecord& run, std::vector<std::string> values,
                                   const std::vector<results::MetricRef>& metrics);

// One value of the sweep: its values and the name its run has in results.json.
struct SweepRunRef {
  std::vector<std::string> values;
  std::string run;
};

// The sweep's points on `dataset`, in the order of `refs`. The header (provenance, technique, parameters) is the
// caller's. Throws vprbench::Error naming `results_file` when a run is missing.
std::vector<results::SweepPoint> sweep_points(const results::ResultsDocument& results, const std::string& dataset,
                                              const std::vector<SweepRunRef>& refs, const std::string& results_file,
                                              const std::vector<results::MetricRef>& metrics);

}  // namespace vprbench::analysis
