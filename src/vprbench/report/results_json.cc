#include "vprbench/report/results_json.h"

#include <chrono>
#include <ctime>
#include <fstream>
#include <thread>

#include <sys/utsname.h>
#include <unistd.h>

namespace vprbench {

namespace {
nlohmann::json optional_number(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json dataset_to_json(const Dataset& dataset) {
  return {{"name", dataset.name},
          {"path", dataset.root.string()},
          {"queries", dataset.num_queries},
          {"refs", dataset.num_refs},
          {"true_negatives", dataset.ground_truth.num_true_negatives()},
          {"has_images", dataset.has_images()},
          {"ground_truth_file", dataset.ground_truth_report.file.string()},
          {"ground_truth_dropped_refs", dataset.ground_truth_report.dropped_out_of_range}};
}

nlohmann::json timing_to_json(const TechniqueTiming& timing) {
  return {{"encode_s_per_image", optional_number(timing.encode_s_per_image)},
          {"match_s_per_pair", optional_number(timing.match_s_per_pair)},
          {"match_s_per_pair_float64", optional_number(timing.match_s_per_pair_float64)},
          {"decode_s_per_image", optional_number(timing.decode_s_per_image)},
          {"model_load_s", optional_number(timing.model_load_s)},
          {"encode_wall_s", optional_number(timing.encode_wall_s)},
          {"match_wall_s", optional_number(timing.match_wall_s)},
          {"source", timing.source}};
}

nlohmann::json descriptor_to_json(const DescriptorInfo& descriptor) {
  return {{"dims", descriptor.dims}, {"bytes", descriptor.bytes}, {"dtype", descriptor.dtype}, {"note", descriptor.note}};
}

nlohmann::json machine_to_json() {
  nlohmann::json machine;
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) == 0) machine["hostname"] = host;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon != std::string::npos) machine["cpu"] = line.substr(line.find_first_not_of(' ', colon + 1));
    break;
  }
  machine["cores"] = std::thread::hardware_concurrency();
  utsname names{};
  if (uname(&names) == 0) machine["os"] = std::string(names.sysname) + " " + names.release + " " + names.machine;
  return machine;
}

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace vprbench
