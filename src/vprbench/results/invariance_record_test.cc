// InvarianceDocument's look-ups.
#include "vprbench/results/invariance_record.h"

#include <gtest/gtest.h>

namespace vprbench::results {
namespace {

InvarianceRun run_of(const std::string& set, const std::string& technique) {
  InvarianceRun run;
  run.set = set;
  run.technique.name = technique;
  return run;
}

TEST(InvarianceRecord, FindsARunBySetAndTechniqueAndListsTechniquesInFirstAppearanceOrder) {
  InvarianceDocument document;
  EXPECT_EQ(document.find("a", "hog"), nullptr);
  EXPECT_TRUE(document.techniques().empty());
  document.runs = {run_of("a", "hog"), run_of("a", "cohog"), run_of("b", "hog"), run_of("b", "cnn")};
  ASSERT_NE(document.find("b", "hog"), nullptr);
  EXPECT_EQ(document.find("b", "hog"), &document.runs[2]);
  EXPECT_EQ(document.find("a", "cnn"), nullptr);
  EXPECT_EQ(document.techniques(), (std::vector<std::string>{"hog", "cohog", "cnn"}));
}

}  // namespace
}  // namespace vprbench::results
