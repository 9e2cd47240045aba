#include "vprbench/core/file_names.h"

#include <gtest/gtest.h>

namespace vprbench {
namespace {

TEST(FileNames, SafeNamesAndUniqueStems) {
  EXPECT_EQ(file_safe_name("a b/../c"), "a_b____c");
  EXPECT_EQ(file_safe_name(""), "unnamed");
  UniqueFileNames stems;
  EXPECT_EQ(stems.claim("x y"), "x_y");
  EXPECT_EQ(stems.claim("x_y"), "x_y_2");
}

TEST(FileNames, RepeatedDisplayNamesGetNumbered) {
  const std::vector<std::string> names = unique_display_names({"hog", "cohog", "hog", "hog"});
  EXPECT_EQ(names, (std::vector<std::string>{"hog", "cohog", "hog-2", "hog-3"}));
}

}  // namespace
}  // namespace vprbench
