#include "vprbench/technique/precomputed.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/npz_writer.h"
#include "vprbench/testing/technique_scores.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;

TEST(Precomputed, DescriptorPairIsMatchedByCosine) {
  testing::TempDir dir;
  const float queries[] = {1, 0, 0, 2};       // (2, 2)
  const double refs[] = {1, 1, 0, -3, 0, 0};  // (3, 2) float64; the last row is zero
  write_npy(dir.path() / "query.npy", queries, {2, 2});
  write_npy(dir.path() / "ref.npy", refs, {3, 2});
  const auto output = testing::load_precomputed_whole({dir.path().string(), false, ""}, "any");
  ASSERT_EQ(output.scores.rows, 2u);
  ASSERT_EQ(output.scores.cols, 3u);
  // Matched in float32 (sgemm, docs/search.md): equal to the float64 cosine to float rounding.
  const double h = 1.0 / std::sqrt(2.0);
  EXPECT_NEAR(output.scores.at(0, 0), h, 1e-7);
  EXPECT_NEAR(output.scores.at(0, 1), 0.0, 1e-7);
  EXPECT_NEAR(output.scores.at(1, 0), h, 1e-7);
  EXPECT_NEAR(output.scores.at(1, 1), -1.0, 1e-7);
  EXPECT_TRUE(std::isnan(output.scores.at(0, 2)));  // cosine with a zero vector is undefined
  ASSERT_TRUE(output.descriptor);
  EXPECT_EQ(output.descriptor->dims, 2u);
  EXPECT_EQ(output.descriptor->dtype, "float32");
}

TEST(Precomputed, DistanceMatrixIsNegated) {
  testing::TempDir dir;
  const double distances[] = {0.5, 2.0, 3.0, 0.25};
  write_npy(dir.path() / "d.npy", distances, {2, 2});
  const auto output = testing::load_precomputed_whole({(dir.path() / "d.npy").string(), true, ""}, "x");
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
  const auto output = testing::evaluate_whole(*technique, dataset);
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

// Descriptors with the same values as float16 in an .npz (stored and deflated) and as float32 in a folder of
// .npy files score the same; the descriptor is reported as float16.
TEST(Precomputed, NpzBundleOfFloat16DescriptorsMatchesTheFolderForm) {
  testing::TempDir dir;
  const float queries[] = {1, 0, 0, 2, 0.5f, -0.25f};  // (3, 2)
  const std::uint16_t queries_f2[] = {0x3c00, 0, 0, 0x4000, 0x3800, 0xb400};
  const float refs[] = {1, 1, 0, -3};  // (2, 2)
  const std::uint16_t refs_f2[] = {0x3c00, 0x3c00, 0, 0xc200};
  write_npy(dir.path() / "folder" / "query.npy", queries, {3, 2});
  write_npy(dir.path() / "folder" / "ref.npy", refs, {2, 2});
  const auto folder = testing::load_precomputed_whole({(dir.path() / "folder").string(), false, ""}, "any");
  const std::vector<std::pair<std::string, std::string>> bundles[] = {
      {{"query.npy", testing::npy_file_bytes("<f2", {3, 2}, queries_f2, sizeof(queries_f2))},
       {"ref.npy", testing::npy_file_bytes("<f2", {2, 2}, refs_f2, sizeof(refs_f2))}},
      {{"queries_descriptors.npy", testing::npy_file_bytes("<f2", {3, 2}, queries_f2, sizeof(queries_f2))},
       {"database_descriptors.npy", testing::npy_file_bytes("<f2", {2, 2}, refs_f2, sizeof(refs_f2))}}};
  for (const bool compressed : {false, true}) {
    for (const auto& members : bundles) {
      SCOPED_TRACE(members[0].first + (compressed ? " deflated" : " stored"));
      const fs::path file = dir.path() / "bundle.npz";
      testing::write_npz(file, members, compressed);
      const auto npz = testing::load_precomputed_whole({file.string(), false, ""}, "any");
      EXPECT_EQ(npz.scores.rows, 3u);
      EXPECT_EQ(npz.scores.cols, 2u);
      EXPECT_EQ(npz.scores.values, folder.scores.values);
      ASSERT_TRUE(npz.descriptor);
      EXPECT_EQ(npz.descriptor->dtype, "float16");
      EXPECT_EQ(npz.descriptor->bytes, 4u);
    }
  }
  EXPECT_EQ(create_technique("precomputed:" + (dir.path() / "bundle.npz").string())->name(), "bundle");
  // Neither pair nor a similarity matrix: the error lists what the bundle holds.
  testing::write_npz(dir.path() / "other.npz", {bundles[0][0]}, false);
  try {
    testing::load_precomputed_whole({(dir.path() / "other.npz").string(), false, ""}, "any");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("other.npz: .npz holds 'query'; expected"), std::string::npos) << e.what();
  }
  const double similarity[] = {0.5, 2.0, 3.0, 0.25};
  testing::write_npz(dir.path() / "sim.npz",
                     {{"similarity.npy", testing::npy_file_bytes("<f8", {2, 2}, similarity, sizeof(similarity))}},
                     true);
  EXPECT_EQ(testing::load_precomputed_whole({(dir.path() / "sim.npz").string(), true, ""}, "any").scores.at(1, 0),
            -3.0);
}

// A PyTorch user's bundle: `.half()` descriptors saved with np.savez_compressed, read as numpy wrote them.
TEST(Precomputed, NumpyWrittenNpzOfHalfDescriptors) {
  if (!fs::exists("/usr/bin/python3") || std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 with numpy not found; skipping numpy-written .npz files";
  testing::TempDir dir;
  const std::string script =
      "import sys, numpy as np\n"
      "d = sys.argv[1]\n"
      "rng = np.random.default_rng(3)\n"
      "q = rng.standard_normal((5, 16)).astype(np.float16)\n"
      "r = rng.standard_normal((7, 16)).astype(np.float16)\n"
      "np.savez_compressed(d + '/bundle.npz', query=q, ref=r)\n"
      "np.savez(d + '/plain.npz', queries_descriptors=q, database_descriptors=r)\n"
      "qn = q.astype(np.float64); qn /= np.linalg.norm(qn, axis=1, keepdims=True)\n"
      "rn = r.astype(np.float64); rn /= np.linalg.norm(rn, axis=1, keepdims=True)\n"
      "np.save(d + '/expected.npy', qn @ rn.T)\n";
  std::ofstream(dir.path() / "make.py") << script;
  ASSERT_EQ(std::system(("/usr/bin/python3 " + (dir.path() / "make.py").string() + " " + dir.path().string()).c_str()),
            0);
  const std::vector<double> expected = read_npy(dir.path() / "expected.npy").to_doubles();
  for (const char* name : {"bundle.npz", "plain.npz"}) {
    SCOPED_TRACE(name);
    const auto output = testing::load_precomputed_whole({(dir.path() / name).string(), false, ""}, "any");
    ASSERT_EQ(output.scores.values.size(), expected.size());
    // float32 sgemm against numpy's float64 product: float rounding.
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(output.scores.values[i], expected[i], 1e-6) << i;
  }
}

TEST(Precomputed, MissingFolderContentIsAClearError) {
  testing::TempDir dir;
  try {
    testing::load_precomputed_whole({dir.path().string(), false, ""}, "x");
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
    const auto output = testing::load_precomputed_whole({entry.path().string(), false, ""}, "corridor");
    const NpyArray plain = read_npy(entry.path() / "similarity.npy", false);
    EXPECT_EQ(output.scores.values, plain.to_doubles());
    EXPECT_TRUE(output.timing.encode_s_per_image.has_value());
    ++count;
  }
  EXPECT_EQ(count, 10u);
}

}  // namespace
}  // namespace vprbench
