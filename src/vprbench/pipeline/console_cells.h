#pragma once
// The cells of every console table (eval's runs and final table, the sweeps', the invariance tables): metrics by
// their MetricRef, headed by the table's narrow labels ("R@5"), a value with a fixed number of decimals, "—" where
// it is undefined or unknown.
#include <optional>
#include <string>
#include <vector>

#include "vprbench/metrics/metrics.h"
#include "vprbench/results/metric_table.h"
#include "vprbench/results/run_record.h"

namespace vprbench::pipeline {

// "0.381" (decimals 3), "—" for none.
std::string score_cell(const std::optional<double>& value, int decimals = 3);
std::string score_cell(const MetricValue& value, int decimals = 3);

// Seconds shown in milliseconds with 4 significant digits ("250", "0.002"), "—" for none.
std::string milliseconds_cell(const std::optional<double>& seconds);

// Seconds in the unit that reads best: "1.234 s", "12.345 ms", "4.56 µs"; "—" for a negative or NaN value.
std::string seconds_cell(double seconds);

// The narrow labels of `metrics`, and one run's values of them through the metric table.
std::vector<std::string> metric_headers(const std::vector<results::MetricRef>& metrics);
std::vector<std::string> metric_cells(const results::RunRecord& run, const std::vector<results::MetricRef>& metrics,
                                      int decimals);

}  // namespace vprbench::pipeline
