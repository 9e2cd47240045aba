#include "vprbench/core/parallel.h"

#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"

namespace vprbench {
namespace {

TEST(ParallelForIndex, VisitsEveryIndexOnceAndRethrows) {
  std::vector<std::atomic<int>> seen(1000);
  parallel_for_index(seen.size(), 3, [&](std::size_t i) { ++seen[i]; });
  for (const auto& s : seen) EXPECT_EQ(s.load(), 1);
  EXPECT_THROW(parallel_for_index(50, 2,
                                  [](std::size_t i) {
                                    if (i == 17) throw Error("boom");
                                  }),
               Error);
  EXPECT_EQ(resolve_threads(3), 3);
  EXPECT_GE(resolve_threads(0), 1);
}

TEST(ParallelForIndex, TheLowestFailingIndexWinsNotTheFirstToThrow) {
  // Index 1 throws at once while index 0 is still at work; a serial loop would have thrown index 0's error, and
  // so must this (two bad images in a dataset must name the same file every run).
  for (int run = 0; run < 5; ++run) {
    try {
      parallel_for_index(4, 2, [](std::size_t i) {
        if (i == 0) {
          std::this_thread::sleep_for(std::chrono::milliseconds(30));
          throw Error("index 0");
        }
        if (i == 1) throw Error("index 1");
      });
      ADD_FAILURE() << "nothing was thrown";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), "index 0");
    }
  }
}

}  // namespace
}  // namespace vprbench
