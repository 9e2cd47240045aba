#include "vprbench/core/parallel.h"

#include <atomic>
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

}  // namespace
}  // namespace vprbench
