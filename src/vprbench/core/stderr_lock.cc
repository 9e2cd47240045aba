#include "vprbench/core/stderr_lock.h"

namespace vprbench {

std::mutex& stderr_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace vprbench
