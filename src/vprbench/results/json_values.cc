#include "vprbench/results/json_values.h"

#include <cmath>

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

}  // namespace vprbench::results
