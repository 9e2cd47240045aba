#pragma once
// Threading helpers for work spread over our own threads: encoding images, matching queries, training.
// ScopedLibraryThreads reaches into OpenCV and OpenBLAS (link dependencies of core/, no headers of
// other modules), so that what we already split over our threads is not split again by a library.
#include <cstddef>
#include <functional>

namespace vprbench {

// The number of worker threads for a `--threads` / RunContext::threads value (0 = all cores, at least 1).
int resolve_threads(int threads);

// Runs fn(i) for i in [0, n) on `threads` std::threads (work taken one index at a time). Once fn throws, no new
// index starts; the exception of the lowest index that threw is rethrown on the calling thread once every worker
// has stopped, the same one a serial loop would throw.
void parallel_for_index(std::size_t n, int threads, const std::function<void(std::size_t)>& fn);

// Sets OpenCV's and OpenBLAS's internal thread counts for a scope and restores them after, so that a
// per-image timer measures one thread, and work already split over our own threads is not split again.
class ScopedLibraryThreads {
 public:
  ScopedLibraryThreads(int opencv_threads, int blas_threads);
  ~ScopedLibraryThreads();
  ScopedLibraryThreads(const ScopedLibraryThreads&) = delete;
  ScopedLibraryThreads& operator=(const ScopedLibraryThreads&) = delete;

 private:
  int saved_opencv_, saved_blas_;
};

}  // namespace vprbench
