#include "vprbench/technique/spec.h"

#include <gtest/gtest.h>

#include "vprbench/core/error.h"

namespace vprbench {
namespace {

TEST(TechniqueSpec, ParsesNameAndPairs) {
  const auto spec = parse_technique_spec("cnn:model=m.onnx,layer=conv3,pool=gem");
  EXPECT_EQ(spec.name, "cnn");
  EXPECT_EQ(spec.params.at("model"), "m.onnx");
  EXPECT_EQ(spec.params.at("pool"), "gem");
  EXPECT_EQ(parse_technique_spec("hog").params.size(), 0u);
}

TEST(TechniqueSpec, PrecomputedKeepsThePathWhole) {
  const auto spec = parse_technique_spec("precomputed:/data/a=b,c/x.npy");
  EXPECT_EQ(spec.argument, "/data/a=b,c/x.npy");
  EXPECT_TRUE(spec.params.empty());
}

TEST(TechniqueSpec, RejectsMalformedPairs) {
  EXPECT_THROW(parse_technique_spec("hog:cell"), Error);
  EXPECT_THROW(parse_technique_spec("hog:=3"), Error);
  EXPECT_THROW(parse_technique_spec("hog:cell=1,cell=2"), Error);
  EXPECT_THROW(parse_technique_spec(":cell=1"), Error);
}

TEST(SpecParams, TypedAccessDefaultsAndUnknownKeys) {
  SpecParams params("hog", {{"cell", "8"}, {"l2", "yes"}});
  EXPECT_EQ(params.get_int("cell", 16, ""), 8);
  EXPECT_EQ(params.get_int("block", 16, ""), 16);
  EXPECT_TRUE(params.get_bool("l2", false, ""));
  EXPECT_NO_THROW(params.reject_unknown());
  EXPECT_EQ(params.canonical_spec(), "hog:cell=8,block=16,l2=yes");

  SpecParams typo("hog", {{"cel", "8"}});
  typo.get_int("cell", 16, "");
  EXPECT_THROW(typo.reject_unknown(), Error);
  SpecParams bad("hog", {{"cell", "eight"}});
  EXPECT_THROW(bad.get_int("cell", 16, ""), Error);
  SpecParams bad_double("x", {{"et", "0.4x"}});
  EXPECT_THROW(bad_double.get_double("et", 0.4, ""), Error);
}

}  // namespace
}  // namespace vprbench
