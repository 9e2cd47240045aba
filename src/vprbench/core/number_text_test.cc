#include "vprbench/core/number_text.h"

#include <cmath>
#include <cstdlib>
#include <limits>

#include <gtest/gtest.h>

namespace vprbench {
namespace {

TEST(ExactNumberText, ShortestFormThatReadsBack) {
  EXPECT_EQ(exact_number_text(0.1), "0.1");
  EXPECT_EQ(exact_number_text(1), "1");
  EXPECT_EQ(exact_number_text(-2.5), "-2.5");
  EXPECT_EQ(exact_number_text(std::nan("")), "nan");
  EXPECT_EQ(exact_number_text(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(exact_number_text(-std::numeric_limits<double>::infinity()), "-inf");
  for (const double v : {1.0 / 3.0, 2.0 / 3.0 * 1e-300, 123456789.123456789, std::numeric_limits<double>::min(),
                         std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min()})
    EXPECT_EQ(std::strtod(exact_number_text(v).c_str(), nullptr), v) << exact_number_text(v);
}

}  // namespace
}  // namespace vprbench
