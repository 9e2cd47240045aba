#pragma once
// How results were made, for results.json's header: where (the machine) and when.
#include <string>

#include <nlohmann/json.hpp>

namespace vprbench::results {

// Hostname, CPU model, cores, OS.
nlohmann::json machine_to_json();
// UTC now as ISO 8601, e.g. 2026-12-13T06:00:00Z.
std::string utc_timestamp();

}  // namespace vprbench::results
