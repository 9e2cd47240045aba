#pragma once
// JSON values shared by the writers of results.json and invariance.json, so both spell a number and a
// timing the same way.
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "vprbench/core/timing.h"

namespace vprbench::results {

// JSON has no NaN or infinity: a non-finite number is written as null (and read back as NaN).
nlohmann::json json_number(double value);
nlohmann::json json_number(const std::optional<double>& value);  // null when absent too
// Every TechniqueTiming field; absent figures are null.
nlohmann::json timing_to_json(const TechniqueTiming& timing);

// The JSON in `file`. Throws vprbench::Error "FILE: cannot open (run `vprbench COMMAND --out DIR` first)" when it
// cannot be read, and "FILE: not valid JSON (...)" when it does not parse; `command` names what writes it.
nlohmann::json parse_json_file(const std::filesystem::path& file, const std::string& command);

}  // namespace vprbench::results
