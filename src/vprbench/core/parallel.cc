#include "vprbench/core/parallel.h"

#include <cblas.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include <opencv2/core/utility.hpp>

namespace vprbench {

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void parallel_for_index(std::size_t n, int threads, const std::function<void(std::size_t)>& fn) {
  const auto workers = static_cast<std::size_t>(std::max(1, threads));
  if (workers == 1 || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  // The error of the lowest failing index wins, not the first to be thrown: indices are taken in order and a
  // worker finishes the one it holds, so every index below a failure runs, and the error is the one a serial run
  // raises, whichever thread got there first (two bad images give the same message every run).
  std::exception_ptr first_error;
  std::size_t first_error_index = n;
  std::mutex error_mutex;
  auto work = [&] {
    for (std::size_t i = next++; i < n && !failed; i = next++) {
      try {
        fn(i);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (i < first_error_index) {
          first_error = std::current_exception();
          first_error_index = i;
        }
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < std::min(workers, n); ++t) pool.emplace_back(work);
  work();
  for (auto& thread : pool) thread.join();
  if (first_error) std::rethrow_exception(first_error);
}

ScopedLibraryThreads::ScopedLibraryThreads(int opencv_threads, int blas_threads)
    : saved_opencv_(cv::getNumThreads()), saved_blas_(openblas_get_num_threads()) {
  cv::setNumThreads(opencv_threads);
  openblas_set_num_threads(blas_threads);
}

ScopedLibraryThreads::~ScopedLibraryThreads() {
  cv::setNumThreads(saved_opencv_);
  openblas_set_num_threads(saved_blas_);
}

}  // namespace vprbench
