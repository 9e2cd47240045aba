// The sweep plan: `--param` texts and their expansion into one spec and display name per value, worked by hand;
// and each bad input refused with one line naming what is wrong.
#include "vprbench/analysis/sweep_plan.h"

#include <gtest/gtest.h>

#include "vprbench/testing/test_support.h"

namespace vprbench::analysis {
namespace {

using testing::error_of;

TEST(SweepPlan, ParsesAParameterAndItsValuesInOrder) {
  const SweepParameter p = parse_sweep_parameter("cell=64,8,16");
  EXPECT_EQ(p.name, "cell");
  EXPECT_EQ(p.values, (std::vector<std::string>{"64", "8", "16"}));
  EXPECT_EQ(parse_sweep_parameter("et=0.5").values, std::vector<std::string>{"0.5"});
}

TEST(SweepPlan, RefusesMalformedParameterTexts) {
  EXPECT_EQ(error_of([] { parse_sweep_parameter("cell"); }),
            "--param 'cell': expected NAME=V1,V2,... (e.g. cell=8,16,32)");
  EXPECT_EQ(error_of([] { parse_sweep_parameter("=8"); }), "--param '=8': expected NAME=V1,V2,... (e.g. cell=8,16,32)");
  EXPECT_EQ(error_of([] { parse_sweep_parameter("cell=8,,16"); }), "--param 'cell=8,,16': an empty value");
  EXPECT_EQ(error_of([] { parse_sweep_parameter("cell="); }), "--param 'cell=': an empty value");
  EXPECT_EQ(error_of([] { parse_sweep_parameter("cell=8,16,8"); }), "--param 'cell=8,16,8': value '8' given twice");
}

TEST(SweepPlan, ExpandsABareSpecIntoOneSpecAndNamePerValue) {
  const SweepPlan plan = expand_sweep("hog", {{"cell", {"8", "16"}}});
  EXPECT_EQ(plan.family, "hog");
  EXPECT_EQ(plan.parameters, std::vector<std::string>{"cell"});
  ASSERT_EQ(plan.steps.size(), 2u);
  EXPECT_EQ(plan.steps[0].spec, "hog:cell=8");
  EXPECT_EQ(plan.steps[0].name, "hog cell=8");
  EXPECT_EQ(plan.steps[0].values, std::vector<std::string>{"8"});
  EXPECT_EQ(plan.steps[1].spec, "hog:cell=16");
  EXPECT_EQ(plan.steps[1].name, "hog cell=16");
}

TEST(SweepPlan, KeepsTheBaseSpecsOtherParameters) {
  const SweepPlan plan = expand_sweep("cohog:et=0.5", {{"cell", {"16", "32"}}});
  ASSERT_EQ(plan.steps.size(), 2u);
  EXPECT_EQ(plan.steps[1].spec, "cohog:et=0.5,cell=32");
  EXPECT_EQ(plan.steps[1].name, "cohog cell=32");
}

TEST(SweepPlan, StepsFurtherParametersInLockstep) {
  const SweepPlan plan = expand_sweep("hog", {{"cell", {"8", "16"}}, {"block", {"16", "32"}}, {"stride", {"8", "16"}}});
  EXPECT_EQ(plan.parameters, (std::vector<std::string>{"cell", "block", "stride"}));
  ASSERT_EQ(plan.steps.size(), 2u);
  EXPECT_EQ(plan.steps[1].spec, "hog:cell=16,block=32,stride=16");
  EXPECT_EQ(plan.steps[1].name, "hog cell=16 block=32 stride=16");
  EXPECT_EQ(plan.steps[1].values, (std::vector<std::string>{"16", "32", "16"}));
}

TEST(SweepPlan, RefusesAParameterTheTechniqueDoesNotHave) {
  EXPECT_EQ(error_of([] {
              expand_sweep("hog", {{"cel", {"8"}}});
            }),
            "--param cel: hog has no parameter 'cel' (its parameters: size, block, stride, cell, bins)");
}

TEST(SweepPlan, RefusesUnknownTechniquesPrecomputedAndClashes) {
  EXPECT_NE(error_of([] {
              expand_sweep("hogg", {{"cell", {"8"}}});
            }).find("unknown technique 'hogg' (known: "),
            std::string::npos);
  EXPECT_EQ(error_of([] {
              expand_sweep("precomputed:/x", {{"name", {"a"}}});
            }),
            "--technique 'precomputed:/x': precomputed takes a path, not parameters to sweep");
  EXPECT_EQ(error_of([] {
              expand_sweep("hog:cell=16", {{"cell", {"8"}}});
            }),
            "--param cell: the spec 'hog:cell=16' sets it already (cell=16); leave it out of --technique");
  EXPECT_EQ(error_of([] { expand_sweep("hog", {{"cell", {"8"}}, {"cell", {"16"}}}); }), "--param cell: given twice");
  EXPECT_EQ(error_of([] {
              expand_sweep("hog", {{"cell", {"8", "16"}}, {"block", {"16"}}});
            }),
            "--param block: 1 values, but --param cell has 2 (parameters swept together step in lockstep)");
  EXPECT_EQ(error_of([] { expand_sweep("hog", {}); }),
            "sweep: give the parameter to sweep with --param NAME=V1,V2,...");
}

}  // namespace
}  // namespace vprbench::analysis
