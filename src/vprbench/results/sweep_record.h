#pragma once
// The record of one `vprbench sweep`: a technique run once per value of one of its spec parameters (and of any
// parameters swept in step with it), and what each run gave, read from results.json through the metric table.
// sweep_json.h writes and reads it; the report draws it (report/sweep_section.h).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vprbench/results/metric_table.h"
#include "vprbench/results/provenance.h"

namespace vprbench::results {

// One value of the sweep: its run in results.json and the figures the paper's descriptor-size table gives.
struct SweepPoint {
  std::vector<std::string> values;  // one per SweepDocument::parameters, as given on the command line
  std::string run;                  // the run's technique name in results.json ("hog cell=8")
  std::string spec;                 // the run's full spec, defaults included
  // Undefined metrics and unknown sizes or times are empty (null in sweep.json).
  std::vector<std::optional<double>> metrics;  // aligned with SweepDocument::metrics
  std::optional<std::size_t> dims, bytes;
  std::string dtype;                        // "" when the technique does not say
  std::optional<double> encode_s, match_s;  // t_e per image and t_m per pair, in seconds
};

struct SweepDocument : Provenance {
  std::string dataset;                  // the dataset's name in results.json
  std::string technique;                // the base spec as given ("hog", "cohog:et=0.5")
  std::vector<std::string> parameters;  // the swept parameter first, then any swept in step with it
  // The accuracy metrics each point holds, in this order (the paper's descriptor-size table: AUC-PR and R@1).
  std::vector<MetricRef> metrics{MetricRef::of(MetricId::kAucPr), MetricRef::recall_at(1)};
  std::vector<SweepPoint> points;  // in the order the values were given (an --append's after the earlier)

  const std::string& parameter() const { return parameters.front(); }
  // "8" for a single parameter, "8 / 16 / 8" for several (in `parameters` order).
  static std::string value_label(const SweepPoint& point);
  // "cell" or "cell / block / stride".
  std::string parameter_label() const;
};

}  // namespace vprbench::results
