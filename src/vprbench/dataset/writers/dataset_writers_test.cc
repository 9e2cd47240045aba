// The dataset writers' files: ground_truth_new.npy loaded by numpy (/usr/bin/python3) and by vprbench's own
// reader, against a ground truth written here by hand and against VPR-Bench's own corridor file; the csv
// ground truth read back; the writer table.
#include "vprbench/dataset/writers/dataset_writers.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "vprbench/core/error.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;

bool dw_numpy_available() {
  return fs::exists("/usr/bin/python3") && std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") == 0;
}

std::string dw_python(const std::string& script, const fs::path& scratch) {
  const fs::path file = scratch / "check.py", out = scratch / "check.out";
  std::ofstream(file) << script;
  const int status = std::system(("/usr/bin/python3 " + file.string() + " > " + out.string() + " 2>&1").c_str());
  return (status == 0 ? "" : "FAILED: ") + testing::read_text(out);
}

// Query 0 sees refs 0 and 1, query 1 is a new place (true negative), query 2 sees ref 300 (a BININT2).
GroundTruth dw_hand_ground_truth() { return GroundTruth{{{0, 1}, {}, {300}}}; }

TEST(DatasetWriters, VprbenchGroundTruthLoadsInNumpyAsTheOriginalsDo) {
  if (!dw_numpy_available()) GTEST_SKIP() << "/usr/bin/python3 with numpy not found; skipping the numpy check";
  testing::TempDir dir;
  const fs::path file = dir.path() / "ground_truth_new.npy";
  write_vprbench_ground_truth(file, dw_hand_ground_truth());
  // What VPR-Bench's own files hold (docs/datasets.md): column 0 a Python int, column 1 a list of ints,
  // [-1] for a new place.
  const std::string out = dw_python(
      "import numpy as np\n"
      "a = np.load('" +
          file.string() +
          "', allow_pickle=True)\n"
          "print(a.dtype, a.shape)\n"
          "for q, refs in a: print(type(q).__name__, q, type(refs).__name__, refs)\n",
      dir.path());
  EXPECT_EQ(out,
            "object (3, 2)\n"
            "int 0 list [0, 1]\n"
            "int 1 list [-1]\n"
            "int 2 list [300]\n");
}

TEST(DatasetWriters, VprbenchGroundTruthReadsBackThroughVprbenchsReader) {
  testing::TempDir dir;
  const fs::path file = dir.path() / "ground_truth_new.npy";
  write_vprbench_ground_truth(file, dw_hand_ground_truth());
  GroundTruthLoadReport report;
  const GroundTruth back = load_ground_truth_file(file, 301, &report);
  EXPECT_EQ(back.refs, dw_hand_ground_truth().refs);
  EXPECT_EQ(report.dropped_out_of_range, 0u);
  EXPECT_EQ(back.num_true_negatives(), 1u);
}

TEST(DatasetWriters, CsvGroundTruthHasTheReadersFormatAndReadsBack) {
  testing::TempDir dir;
  const fs::path file = dir.path() / "ground_truth.csv";
  write_csv_ground_truth(file, dw_hand_ground_truth());
  EXPECT_EQ(testing::read_text(file), "query,refs\n0,0 1\n1,\n2,300\n");
  EXPECT_EQ(load_ground_truth_file(file, 301).refs, dw_hand_ground_truth().refs);
}

TEST(DatasetWriters, CorridorGroundTruthWrittenAgainEqualsVprBenchsFileInNumpy) {
  VPRBENCH_REQUIRE_SHARED(original, "datasets/corridor/ground_truth_new.npy");
  if (!dw_numpy_available()) GTEST_SKIP() << "/usr/bin/python3 with numpy not found; skipping the numpy check";
  testing::TempDir dir;
  const GroundTruth gt = load_ground_truth_file(original, 111);
  ASSERT_EQ(gt.num_queries(), 111u);
  const fs::path file = dir.path() / "ground_truth_new.npy";
  write_vprbench_ground_truth(file, gt);
  const std::string out = dw_python(
      "import numpy as np\n"
      "a = np.load('" +
          original.string() +
          "', allow_pickle=True)\n"
          "b = np.load('" +
          file.string() +
          "', allow_pickle=True)\n"
          "same = a.shape == b.shape and a.dtype == b.dtype and all(\n"
          "    a[i][0] == b[i][0] and list(a[i][1]) == list(b[i][1]) and type(a[i][1]) == type(b[i][1])\n"
          "    for i in range(len(a)))\n"
          "print(a.shape, b.shape, same)\n",
      dir.path());
  EXPECT_EQ(out, "(111, 2) (111, 2) True\n");
}

TEST(DatasetWriters, TableNamesAndUnknownName) {
  std::vector<std::string> names;
  for (const auto& w : dataset_writers()) names.push_back(w.name);
  EXPECT_EQ(names, (std::vector<std::string>{"vprbench", "gmberton", "csv"}));
  EXPECT_EQ(testing::error_of([] { dataset_writer_named("kitti"); }),
            "--to: no dataset writer named \"kitti\" (known: vprbench, gmberton, csv)");
}

TEST(DatasetWriters, IndexedNamesAreZeroPaddedAndKeepTheExtension) {
  EXPECT_EQ(indexed_image_name(0, "a/b/x.JPG"), "0000000.JPG");
  EXPECT_EQ(indexed_image_name(42, "@1@2@.png"), "0000042.png");
  EXPECT_EQ(indexed_image_name(12345678, "y.jpeg"), "12345678.jpeg");
}

}  // namespace
}  // namespace vprbench
