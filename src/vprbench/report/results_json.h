#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "vprbench/dataset/dataset.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/technique/technique.h"

namespace vprbench {

// The pieces of results.json (docs/results-format.md), so that every writer spells the keys one way.
nlohmann::json dataset_to_json(const Dataset& dataset);
nlohmann::json timing_to_json(const TechniqueTiming& timing);
nlohmann::json descriptor_to_json(const DescriptorInfo& descriptor);
// Where and on what the results were made: hostname, CPU model, cores, OS.
nlohmann::json machine_to_json();
// UTC now as ISO 8601, e.g. 2026-12-13T06:00:00Z.
std::string utc_timestamp();

}  // namespace vprbench
