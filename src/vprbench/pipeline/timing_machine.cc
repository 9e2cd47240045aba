#include "vprbench/pipeline/timing_machine.h"

#include <cblas.h>
#include <dlfcn.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/core/version.hpp>

#include "vprbench/results/provenance.h"
#include "vprbench/technique/cnn/dnn_backends.h"

namespace vprbench::pipeline {

namespace {

std::string timing_first_line(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

// The largest cache sysfs lists for cpu0, else /proc/cpuinfo's "cache size" (which on AMD is the L2).
std::string timing_cache_text() {
  std::string best;
  int best_level = 0;
  for (int i = 0; i < 8; ++i) {
    const std::string dir = "/sys/devices/system/cpu/cpu0/cache/index" + std::to_string(i) + "/";
    const std::string level = timing_first_line(dir + "level"), size = timing_first_line(dir + "size");
    if (level.empty() || size.empty()) continue;
    if (std::atoi(level.c_str()) > best_level) {
      best_level = std::atoi(level.c_str());
      best = "L" + level + " " + size + " (sysfs, cpu0)";
    }
  }
  if (!best.empty()) return best;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("cache size", 0) == 0) {
      const auto colon = line.find(':');
      if (colon == std::string::npos) break;
      std::string out = line.substr(line.find_first_not_of(' ', colon + 1));
      out += " (/proc/cpuinfo \"cache size\"; sysfs lists no cache levels; on AMD this is the L2 per core)";
      return out;
    }
  return "unknown (neither sysfs nor /proc/cpuinfo says)";
}

// The shared object that defines `symbol` (dladdr), or "" when unknown.
std::string timing_library_of(const void* symbol) {
  Dl_info info{};
  if (!symbol || !dladdr(symbol, &info) || !info.dli_fname) return "";
  // The loaded name is often an alternatives link (libopenblas.so.0): name the file it resolves to as well.
  std::string name = info.dli_fname;
  std::error_code ec;
  const auto real = std::filesystem::canonical(name, ec);
  if (!ec && real.string() != name) name.append(" -> ").append(real.string());
  return name;
}

}  // namespace

std::string load_average_text() {
  std::istringstream in(timing_first_line("/proc/loadavg"));
  std::string a, b, c;
  if (!(in >> a >> b >> c)) return "unknown";
  return a + " " + b + " " + c;
}

results::TimingMachine probe_timing_machine() {
  results::TimingMachine m;
  const nlohmann::json general = results::machine_to_json();
  m.hostname = general.value("hostname", "");
  m.os = general.value("os", "");
  m.cpu_model = general.value("cpu", "unknown");
  m.logical_cores = general.value("cores", 0u);
  m.cache = timing_cache_text();
  m.threads_used = 1;
  // OpenBLAS is what the build links (core/parallel.cc already calls it); these name its kernel and build.
  m.blas_library = timing_library_of(reinterpret_cast<const void*>(&openblas_get_config));
  if (m.blas_library.empty()) m.blas_library = "OpenBLAS (library path unknown)";
  m.blas_core = openblas_get_corename() ? openblas_get_corename() : "unknown";
  m.blas_config = openblas_get_config() ? openblas_get_config() : "unknown";
  m.blas_threads = openblas_get_num_threads();
  m.opencv_version = CV_VERSION;
  for (const auto& [backend, target] : cnn::dnn_backend_targets()) m.dnn_backends.push_back(backend + "/" + target);
  m.dnn_cpu_only = !cnn::offers_other_than_cpu();
  m.load_before = load_average_text();
  return m;
}

}  // namespace vprbench::pipeline
