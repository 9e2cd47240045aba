#include "vprbench/core/phase_log.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>

#include "vprbench/core/stderr_lock.h"

namespace vprbench {

bool phase_log_enabled() {
  static const bool enabled = std::getenv("VPRBENCH_PHASES") != nullptr;
  return enabled;
}

void log_phase(const std::string& name, double seconds) {
  if (!phase_log_enabled()) return;
  const std::lock_guard lock(stderr_mutex());
  std::fprintf(stderr, "vprbench phase: %s %.4f\n", name.c_str(), seconds);
}

double seconds_since_process_start() {
  // Field 22 of /proc/self/stat, after the command name in parentheses (which may hold spaces).
  std::ifstream in("/proc/self/stat");
  const std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream fields(stat.substr(close + 2));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
  }
  timespec now{};
  if (clock_gettime(CLOCK_BOOTTIME, &now) != 0) return 0;
  const double start = std::strtod(field.c_str(), nullptr) / static_cast<double>(sysconf(_SC_CLK_TCK));
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9 - start;
}

}  // namespace vprbench
