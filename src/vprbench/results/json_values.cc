#include "vprbench/results/json_values.h"

#include <cmath>
#include <fstream>

#include "vprbench/core/error.h"

namespace vprbench::results {

nlohmann::json json_number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json json_number(const std::optional<double>& value) {
  return value ? json_number(*value) : nlohmann::json(nullptr);
}

nlohmann::json timing_to_json(const TechniqueTiming& t) {
  return {{"encode_s_per_image", json_number(t.encode_s_per_image)},
          {"match_s_per_pair", json_number(t.match_s_per_pair)},
          {"match_s_per_pair_float64", json_number(t.match_s_per_pair_float64)},
          {"decode_s_per_image", json_number(t.decode_s_per_image)},
          {"model_load_s", json_number(t.model_load_s)},
          {"encode_wall_s", json_number(t.encode_wall_s)},
          {"match_wall_s", json_number(t.match_wall_s)},
          {"source", t.source}};
}

nlohmann::json parse_json_file(const std::filesystem::path& file, const std::string& command) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open (run `vprbench " + command + " --out DIR` first)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(file.string() + ": not valid JSON (" + std::string(e.what()) + ")");
  }
}

}  // namespace vprbench::results
