#pragma once
// A metric value as the report shows it, by its unit: scores with 3 decimals, times in milliseconds, sizes
// in B / KiB / MiB; "—" for an undefined value.
#include <string>

#include "vprbench/metrics/metrics.h"
#include "vprbench/results/metric_table.h"

namespace vprbench::report {

std::string value_text(double v, results::Unit unit);
std::string value_text(const MetricValue& v, results::Unit unit);

}  // namespace vprbench::report
