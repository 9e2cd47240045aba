#include "vprbench/core/phase_log.h"

#include <cstdio>
#include <cstdlib>
#include <mutex>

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

}  // namespace vprbench
