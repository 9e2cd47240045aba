#include "vprbench/core/text_table.h"

#include <gtest/gtest.h>

namespace vprbench {
namespace {

TEST(TextTable, PadsColumnsByCodePointsAndTrimsLineEnds) {
  // "—" is 3 bytes but one column wide; the widest cells are "name" (4) and "1.00" (4).
  const std::string table = text_table({{"name", "x"}, {"a", "1.00"}, {"—", ""}}, "  ");
  EXPECT_EQ(table, "  name  x\n  a     1.00\n  —\n");
}

}  // namespace
}  // namespace vprbench
