#include "vprbench/analysis/sweep.h"

#include "vprbench/core/error.h"
#include "vprbench/results/metric_table.h"

namespace vprbench::analysis {

results::SweepPoint sweep_point_of(const results::RunRecord& run, std::vector<std::string> values,
                                   const std::vector<results::MetricRef>& metrics) {
  using results::metric_column;
  using results::MetricId;
  results::SweepPoint p;
  p.values = std::move(values);
  p.run = run.technique.name;
  p.spec = run.technique.spec;
  for (const auto& metric : metrics) p.metrics.push_back(results::column_of(metric).get(run).value);
  if (const auto bytes = metric_column(MetricId::kDescriptorBytes).get(run).value)
    p.bytes = static_cast<std::size_t>(*bytes);
  if (run.descriptor) {
    p.dims = run.descriptor->dims;
    p.dtype = run.descriptor->dtype;
  }
  p.encode_s = metric_column(MetricId::kEncodeTime).get(run).value;
  p.match_s = metric_column(MetricId::kMatchTime).get(run).value;
  return p;
}

std::vector<results::SweepPoint> sweep_points(const results::ResultsDocument& results, const std::string& dataset,
                                              const std::vector<SweepRunRef>& refs, const std::string& results_file,
                                              const std::vector<results::MetricRef>& metrics) {
  std::vector<results::SweepPoint> points;
  for (const auto& ref : refs) {
    const results::RunRecord* run = results.find(dataset, ref.run);
    if (!run) throw Error(results_file + ": no run of '" + ref.run + "' on '" + dataset + "'");
    points.push_back(sweep_point_of(*run, ref.values, metrics));
  }
  return points;
}

}  // namespace vprbench::analysis
