#pragma once
#include <mutex>

namespace vprbench {

// Held while a worker thread writes to stderr (progress lines, core/progress.h) and while stderr is
// silenced around a decoder's own messages (io/image_io.cc), so that a progress line is never lost to the
// silencing nor cut into by another thread's line.
std::mutex& stderr_mutex();

}  // namespace vprbench
