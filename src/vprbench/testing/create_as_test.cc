#include "vprbench/testing/create_as.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "vprbench/technique/hog/hog.h"

namespace vprbench {
namespace {

TEST(CreateAs, GivesTheConcreteTechnique) {
  const auto hog = testing::create_as<HogTechnique>("hog:cell=8");
  ASSERT_NE(hog, nullptr);
  EXPECT_EQ(hog->spec(), "hog:size=512,block=16,stride=8,cell=8,bins=9");
}

TEST(CreateAs, TheWrongTypeIsAnErrorNamingTheSpec) {
  try {
    testing::create_as<HogTechnique>("cohog");
    FAIL() << "expected an error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'cohog'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vprbench
