// EvaluateOptions::technique_names: a caller's display names (vprbench sweep) replace the techniques' own, still
// made unique; a list that does not match the specs is refused before anything is built.
#include <gtest/gtest.h>

#include "vprbench/pipeline/prepare.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::pipeline {
namespace {

TEST(PrepareNames, ChosenDisplayNamesReplaceTheTechniquesOwn) {
  testing::TempDir dir;
  EvaluateOptions options;
  options.datasets = {testing::make_dataset(dir.path() / "ds", 2)};
  options.techniques = {"hog:cell=8", "hog", "hog"};
  options.technique_names = {"hog cell=8", "same", "same"};
  options.out = dir.path() / "out";
  const Prepared p = prepare(options);
  ASSERT_EQ(p.techniques.size(), 3u);
  EXPECT_EQ(p.techniques[0].name, "hog cell=8");
  EXPECT_EQ(p.techniques[0].file_stem, "hog_cell_8");
  EXPECT_EQ(p.techniques[1].name, "same");
  EXPECT_EQ(p.techniques[2].name, "same-2");
  options.technique_names.clear();  // the techniques' own names
  EXPECT_EQ(prepare(options).techniques[1].name, "hog-2");
}

TEST(PrepareNames, RefusesAListThatDoesNotMatchTheSpecs) {
  EvaluateOptions options;
  options.datasets = {"d"};
  options.techniques = {"hog", "cohog"};
  options.technique_names = {"a"};
  options.out = "o";
  EXPECT_EQ(testing::error_of([&] { options.check(); }), "eval: 1 technique names for 2 techniques");
  options.technique_names = {"a", ""};
  EXPECT_EQ(testing::error_of([&] { options.check(); }), "eval: an empty technique name");
}

}  // namespace
}  // namespace vprbench::pipeline
