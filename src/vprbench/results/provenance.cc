#include "vprbench/results/provenance.h"

#include <chrono>
#include <ctime>
#include <fstream>
#include <thread>

#include <sys/utsname.h>
#include <unistd.h>

namespace vprbench::results {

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

}  // namespace vprbench::results
