#pragma once
// The statistics parts of results.json (statistics_record.h; docs/results-format.md): a run's "intervals"
// object and the top-level "statistics" object. results_json.cc calls these; the readers are strict and every
// error names the file (`source`) and the JSON path.
#include <string>

#include <nlohmann/json.hpp>

#include "vprbench/results/statistics_record.h"

namespace vprbench::results {

// {"<metric key>": {"lower": x, "upper": y, "replicates": n}, ...}
nlohmann::json intervals_to_json(const MetricIntervals& intervals);
MetricIntervals intervals_from_json(const nlohmann::json& value, const std::string& source, const std::string& where);

// {"method", "replicates", "seed", "confidence", "block_length_rule", "datasets": [{"dataset", "queries",
//  "block_length", "paired": [...], "mcnemar": [...]}]}
nlohmann::json statistics_to_json(const StatisticsRecord& statistics);
StatisticsRecord statistics_from_json(const nlohmann::json& value, const std::string& source, const std::string& where);

}  // namespace vprbench::results
