// The ground-truth format table: which entry reads which file (by its contents, not only its name), the
// names a dataset folder is searched for, and the one error for a file no format reads.
#include "vprbench/dataset/ground_truth_formats.h"

#include <gtest/gtest.h>

#include <fstream>

#include "vprbench/core/error.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using namespace std::string_literals;
using vprbench::testing::TempDir;

void write_bytes(const fs::path& file, const std::string& bytes) { std::ofstream(file, std::ios::binary) << bytes; }

// An .npy v1.0 file: the header for `descr` and `shape`, then `payload` as is.
void write_npy_file(const fs::path& file, const std::string& descr, const std::string& shape,
                    const std::string& payload) {
  const std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': " + shape + ", }\n";
  write_bytes(file, "\x93NUMPY\x01\x00"s + static_cast<char>(header.size()) + '\0' + header + payload);
}

// What np.save writes for an object array of shape (2, 2) holding rows [0, [1, 0]] and [1, [-1]]: a pickled
// ndarray (numpy.core.multiarray._reconstruct, then BUILD with the object list). Split literals keep a hex
// escape from swallowing the opcode after it.
const std::string kObjectArrayPickle =
    "\x80\x02"
    "cnumpy.core.multiarray\n_reconstruct\ncnumpy\nndarray\nK\x00\x85U\x01"
    "b\x87R"s +
    "(K\x01K\x02K\x02\x86" +
    "cnumpy\ndtype\nU\x02O8K\x00K\x01\x87R(K\x03U\x01|NNNJ\xff\xff\xff\xffJ\xff\xff\xff\xffK?tb"s +
    "\x89](K\x00](K\x01K\x00"
    "eK\x01](J\xff\xff\xff\xff"
    "eetb."s;

std::string error_of(const fs::path& file) {
  try {
    load_ground_truth_file(file, 0);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(GroundTruthFormats, TableHasEachFormatOnceWithItsFileNames) {
  using NameAndFiles = std::pair<std::string, std::vector<std::string>>;
  std::vector<NameAndFiles> table;
  for (const auto& format : ground_truth_formats()) {
    table.emplace_back(format.name, format.file_names);
    EXPECT_FALSE(format.description.empty()) << format.name;
  }
  EXPECT_EQ(table, (std::vector<NameAndFiles>{{"vprbench-npy", {"ground_truth_new.npy"}},
                                              {"plain-npy", {"ground_truth_new.npy"}},
                                              {"csv", {"ground_truth.csv"}}}));
  // The search order of a dataset folder, as before the table: npy first, then csv.
  EXPECT_EQ(ground_truth_file_names(), (std::vector<std::string>{"ground_truth_new.npy", "ground_truth.csv"}));
}

TEST(GroundTruthFormats, DetectionPicksTheReaderForEachKind) {
  TempDir dir;
  const fs::path object_dir = dir.path() / "object", plain_dir = dir.path() / "plain", csv_dir = dir.path() / "csv";
  for (const auto& d : {object_dir, plain_dir, csv_dir}) fs::create_directories(d);
  // The two .npy kinds share a file name: the contents pick the reader.
  write_npy_file(object_dir / "ground_truth_new.npy", "|O", "(2, 2)", kObjectArrayPickle);
  const std::int64_t plain[2] = {1, -1};
  write_npy_file(plain_dir / "ground_truth_new.npy", "<i8", "(2,)",
                 std::string(reinterpret_cast<const char*>(plain), sizeof(plain)));
  write_bytes(csv_dir / "ground_truth.csv", "query,refs\n0,1 0\n1,-1\n");

  const std::pair<fs::path, const char*> cases[] = {
      {object_dir, "vprbench-npy"}, {plain_dir, "plain-npy"}, {csv_dir, "csv"}};
  for (const auto& [folder, expected] : cases) {
    SCOPED_TRACE(expected);
    const fs::path file = ground_truth_file_in(folder);
    ASSERT_FALSE(file.empty());
    EXPECT_EQ(detect_ground_truth_format(GroundTruthFile(file)).name, expected);
    const GroundTruth gt = load_ground_truth_file(file, 2);
    ASSERT_EQ(gt.num_queries(), 2u);
    const std::vector<int> first = expected == "plain-npy"s ? std::vector<int>{1} : std::vector<int>{0, 1};
    EXPECT_EQ(gt.refs[0], first);
    EXPECT_TRUE(gt.is_true_negative(1));
  }
  EXPECT_TRUE(ground_truth_file_in(dir.path()).empty());
  EXPECT_EQ(GroundTruthFile(csv_dir / "ground_truth.csv").head().substr(0, 10), "query,refs");
}

TEST(GroundTruthFormats, SharedFilesAreDetectedByContents) {
  VPRBENCH_REQUIRE_SHARED(dir, "datasets/corridor");
  EXPECT_EQ(detect_ground_truth_format(GroundTruthFile(dir / "ground_truth_new.npy")).name, "vprbench-npy");
  EXPECT_EQ(detect_ground_truth_format(GroundTruthFile(dir / "ground_truth.csv")).name, "csv");
  VPRBENCH_REQUIRE_SHARED(reference, "reference_outputs/vprbench_ground_truth/corridor/ground_truth_new.npy");
  EXPECT_EQ(detect_ground_truth_format(GroundTruthFile(reference)).name, "vprbench-npy");
}

TEST(GroundTruthFormats, UnknownFormatErrorListsKnownFormats) {
  TempDir dir;
  const fs::path file = dir.path() / "gt.txt";
  write_bytes(file, "query,refs\n0,1\n");
  EXPECT_EQ(
      error_of(file),
      file.string() + ": unknown ground-truth format (known: vprbench-npy, plain-npy, csv; see `vprbench formats`)");
}

TEST(GroundTruthFormats, UnreadableNpyGivesItsOwnErrorNotUnknownFormat) {
  TempDir dir;
  const fs::path file = dir.path() / "ground_truth_new.npy";
  write_bytes(file, "not numpy at all");
  const std::string msg = error_of(file);
  EXPECT_NE(msg.find(file.string() + ": not an npy file (bad magic)"), std::string::npos) << msg;
}

}  // namespace
}  // namespace vprbench
