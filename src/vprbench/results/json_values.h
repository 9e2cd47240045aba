#pragma once
// JSON values shared by the writers of results.json and invariance.json, so both spell a number and a
// timing the same way.
#include <optional>

#include <nlohmann/json.hpp>

#include "vprbench/core/timing.h"

namespace vprbench::results {

// JSON has no NaN or infinity: a non-finite number is written as null (and read back as NaN).
nlohmann::json json_number(double value);
nlohmann::json json_number(const std::optional<double>& value);  // null when absent too
// Every TechniqueTiming field; absent figures are null.
nlohmann::json timing_to_json(const TechniqueTiming& timing);

}  // namespace vprbench::results
