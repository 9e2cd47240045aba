#include "vprbench/technique/precomputed.h"

#include <cmath>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

TEST(Precomputed, DescriptorPairIsMatchedByCosine) {
  testing::TempDir dir;
  const float queries[] = {1, 0, 0, 2};       // (2, 2)
  const double refs[] = {1, 1, 0, -3, 0, 0};  // (3, 2) float64; the last row is zero
  write_npy(dir.path() / "query.npy", queries, {2, 2});
  write_npy(dir.path() / "ref.npy", refs, {3, 2});
  const auto output = load_precomputed({dir.path().string(), false, ""}, "any");
  ASSERT_EQ(output.scores.rows, 2u);
  ASSERT_EQ(output.scores.cols, 3u);
  const double h = 1.0 / std::sqrt(2.0);
  EXPECT_NEAR(output.scores.at(0, 0), h, 1e-15);
  EXPECT_NEAR(output.scores.at(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(output.scores.at(1, 0), h, 1e-15);
  EXPECT_NEAR(output.scores.at(1, 1), -1.0, 1e-15);
  EXPECT_TRUE(std::isnan(output.scores.at(0, 2)));  // cosine with a zero vector is undefined
  ASSERT_TRUE(output.descriptor);
  EXPECT_EQ(output.descriptor->dims, 2u);
  EXPECT_EQ(output.descriptor->dtype, "float32");
}

TEST(Precomputed, DistanceMatrixIsNegated) {
  testing::TempDir dir;
  const double distances[] = {0.5, 2.0, 3.0, 0.25};
  write_npy(dir.path() / "d.npy", distances, {2, 2});
  const auto output = load_precomputed({(dir.path() / "d.npy").string(), true, ""}, "x");
  EXPECT_EQ(output.scores.at(0, 0), -0.5);
  EXPECT_EQ(output.scores.at(1, 1), -0.25);
}

TEST(Precomputed, DatasetPlaceholderAndSpecParsing) {
  testing::TempDir dir;
  const double scores[] = {1, 0, 0, 1};
  write_npy(dir.path() / "gardens" / "sim.npy", scores, {2, 2});
  auto technique = create_technique("precomputed:" + (dir.path() / "{dataset}" / "sim.npy").string() + ",name=Mine");
  EXPECT_EQ(technique->name(), "Mine");
  EXPECT_FALSE(technique->needs_images());
  Dataset dataset;
  dataset.name = "gardens";
  dataset.num_queries = 2;
  dataset.num_refs = 2;
  const auto output = technique->evaluate(dataset, {});
  EXPECT_EQ(output.scores.at(1, 1), 1.0);
  dataset.num_refs = 3;
  EXPECT_THROW(technique->evaluate(dataset, {}), Error);
}

TEST(Precomputed, NameComesFromTheFolder) {
  EXPECT_EQ(create_technique("precomputed:/a/b/NetVLAD")->name(), "NetVLAD");
  EXPECT_EQ(create_technique("precomputed:/a/b/NetVLAD/")->name(), "NetVLAD");
  EXPECT_EQ(create_technique("precomputed:/a/HOG/precomputed_data_corrected.npy")->name(), "HOG");
  EXPECT_EQ(create_technique("precomputed:/a/mine.npy")->name(), "mine");
  EXPECT_THROW(create_technique("precomputed:"), Error);
  EXPECT_THROW(create_technique("precomputed:/a,distance=maybe"), Error);
}

// An unknown key after the path is refused by name with the known keys, as other techniques do, instead of
// becoming part of the path ("DIR,foo=1: precomputed data not found"). A path holding ',' and '=' stays one.
TEST(Precomputed, UnknownParameterIsNamedWithTheKnownOnes) {
  try {
    create_technique("precomputed:/a/scores,foo=1");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "precomputed: unknown parameter 'foo' (known: path, distance, name)");
  }
  EXPECT_THROW(create_technique("precomputed:/a,name=X,distance=true,typo=2"), Error);
  EXPECT_THROW(create_technique("precomputed:/a,name=X,name=Y"), Error);
  EXPECT_THROW(create_technique("precomputed:/a,path=/b"), Error);
  const auto both = create_technique("precomputed:/a/HOG,name=Mine,distance=true");
  EXPECT_EQ(both->name(), "Mine");
  EXPECT_EQ(both->spec(), "precomputed:/a/HOG,distance=true,name=Mine");
  EXPECT_EQ(create_technique("precomputed:/runs/lr=0.1,bs=8/x.npy")->name(), "x");
  EXPECT_EQ(create_technique("precomputed:/runs/a,b/x.npy,distance=false")->spec(), "precomputed:/runs/a,b/x.npy");
}

TEST(Precomputed, MissingFolderContentIsAClearError) {
  testing::TempDir dir;
  try {
    load_precomputed({dir.path().string(), false, ""}, "x");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(dir.path().string()), std::string::npos);
  }
}

TEST(Precomputed, AllTenVprBenchCorridorFilesLoad) {
  VPRBENCH_REQUIRE_SHARED(root, "reference_outputs/vprbench_precomputed/corridor");
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root)) {
    SCOPED_TRACE(entry.path().string());
    const auto output = load_precomputed({entry.path().string(), false, ""}, "corridor");
    const NpyArray plain = read_npy(entry.path() / "similarity.npy", false);
    EXPECT_EQ(output.scores.values, plain.to_doubles());
    EXPECT_TRUE(output.timing.encode_s_per_image.has_value());
    ++count;
  }
  EXPECT_EQ(count, 10u);
}

}  // namespace
}  // namespace vprbench
