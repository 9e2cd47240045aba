#include "vprbench/results/provenance.h"

#include <chrono>
#include <ctime>
#include <fstream>
#include <thread>

#include <sys/utsname.h>
#include <unistd.h>

#include "vprbench/core/error.h"
#include "vprbench/core/version.h"
#include "vprbench/results/json_reader.h"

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

Provenance provenance_now(const std::string& command, Protocol protocol) {
  Provenance p;
  p.vprbench_version = kVersion;
  p.created_utc = utc_timestamp();
  p.command = command;
  p.machine = machine_to_json();
  p.protocol = protocol_name(protocol);
  return p;
}

void provenance_to_json(const Provenance& p, nlohmann::json& out) {
  out["vprbench_version"] = p.vprbench_version;
  out["created_utc"] = p.created_utc;
  out["command"] = p.command;
  out["machine"] = p.machine;
  out["protocol"] = p.protocol;
}

Provenance provenance_from_json(const StrictJsonReader& r, const nlohmann::json& root) {
  Provenance out;
  out.vprbench_version = r.string(root, "vprbench_version", "");
  out.created_utc = r.string(root, "created_utc", "");
  out.command = r.string(root, "command", "");
  out.protocol = r.string(root, "protocol", "");
  if (out.protocol != "standard" && out.protocol != "vprbench")
    r.fail("protocol", "\"" + out.protocol + "\" is not \"standard\" or \"vprbench\"");
  out.machine = r.object(root, "machine", "");
  return out;
}

void check_same_protocol(const Provenance& earlier, Protocol protocol, const std::filesystem::path& file) {
  if (earlier.protocol != protocol_name(protocol))
    throw Error(file.string() + ": made with --protocol " + earlier.protocol + ", not " + protocol_name(protocol));
}

}  // namespace vprbench::results
