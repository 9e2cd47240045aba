// Ground-truth loading: the 13 VPR-Bench files against the ground_truth.csv beside each (parsed here by the
// test's own few lines, not by the loader), facts known about them, and small hand-made files for each rule.
#include "vprbench/dataset/ground_truth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "vprbench/core/error.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using vprbench::testing::TempDir;

// The CSV rendering read independently: per row, the set of listed refs, {-1} meaning none.
std::vector<std::set<long long>> read_csv_rendering(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::set<long long>> rows;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::stringstream refs(line.substr(line.find(',') + 1));
    std::set<long long> row;
    long long r;
    while (refs >> r) row.insert(r);
    if (row == std::set<long long>{-1}) row.clear();
    rows.push_back(row);
  }
  return rows;
}

struct SharedGt {
  const char* name;
  std::size_t queries;
};
const SharedGt kShared[] = {{"17places", 406},          {"CrossSeason_CoHOG_Dataset", 191},
                            {"ESSEX3IN1_dataset", 210}, {"GardensPointWalking", 200},
                            {"GardensPoint_TN", 400},   {"Living", 32},
                            {"Nordland", 2760},         {"Pittsburgh", 1000},
                            {"SPEDTEST", 607},          {"Synthia-NightToFall", 813},
                            {"Tokyo247", 315},          {"corridor", 111},
                            {"inria_holidays", 300}};

TEST(GroundTruthShared, All13FilesMatchTheirCsvRendering) {
  VPRBENCH_REQUIRE_SHARED(root, "reference_outputs/vprbench_ground_truth");
  for (const auto& [name, queries] : kShared) {
    SCOPED_TRACE(name);
    const fs::path dir = root / name;
    GroundTruthLoadReport report;
    const GroundTruth gt = load_ground_truth_file(dir / "ground_truth_new.npy", /*num_refs=*/0, &report);
    EXPECT_EQ(report.file, dir / "ground_truth_new.npy");
    EXPECT_EQ(report.dropped_out_of_range, 0u);  // R unknown and no negative other than a lone -1
    ASSERT_EQ(gt.num_queries(), queries);
    const auto expected = read_csv_rendering(dir / "ground_truth.csv");
    ASSERT_EQ(expected.size(), queries);
    for (std::size_t q = 0; q < queries; ++q) {
      const std::vector<int>& got = gt.refs[q];
      ASSERT_TRUE(std::is_sorted(got.begin(), got.end()));
      ASSERT_EQ(std::set<long long>(got.begin(), got.end()), expected[q]) << "query " << q;
      ASSERT_EQ(got.size(), expected[q].size()) << "duplicates left in query " << q;
    }
    // The loader's own CSV reading agrees with its npy reading.
    const GroundTruth from_csv = load_ground_truth_file(dir / "ground_truth.csv", 0);
    EXPECT_EQ(from_csv.refs, gt.refs);
  }
}

TEST(GroundTruthShared, GardensPointWalkingOutOfRangeRefsAreDroppedAndCounted) {
  VPRBENCH_REQUIRE_SHARED(dir, "reference_outputs/vprbench_ground_truth/GardensPointWalking");
  std::size_t beyond = 0;
  for (const auto& row : read_csv_rendering(dir / "ground_truth.csv"))
    beyond += static_cast<std::size_t>(std::count_if(row.begin(), row.end(), [](long long r) { return r >= 200; }));
  EXPECT_EQ(beyond, 3u);  // 198 lists 200; 199 lists 200 and 201
  GroundTruthLoadReport report;
  const GroundTruth gt = load_ground_truth_file(dir / "ground_truth_new.npy", 200, &report);
  EXPECT_EQ(report.dropped_out_of_range, beyond);
  EXPECT_EQ(gt.refs[199], (std::vector<int>{197, 198, 199}));
  for (const auto& row : gt.refs)
    for (int r : row) EXPECT_LT(r, 200);
  EXPECT_EQ(gt.num_true_negatives(), 0u);
}

TEST(GroundTruthShared, KnownFacts) {
  VPRBENCH_REQUIRE_SHARED(root, "reference_outputs/vprbench_ground_truth");
  const GroundTruth tn = load_ground_truth_file(root / "GardensPoint_TN/ground_truth_new.npy", 200);
  EXPECT_EQ(tn.num_queries(), 400u);
  EXPECT_EQ(tn.num_true_negatives(), 200u);
  EXPECT_TRUE(tn.is_true_negative(399));
  EXPECT_FALSE(tn.is_true_negative(0));
  EXPECT_EQ(tn.refs[0], (std::vector<int>{0, 1, 2, 3}));

  // Nordland: query i matches refs 10i-1 .. 10i+1 (27592 refs).
  GroundTruthLoadReport nordland_report;
  const GroundTruth nordland = load_ground_truth_file(root / "Nordland/ground_truth_new.npy", 27592, &nordland_report);
  EXPECT_EQ(nordland.num_queries(), 2760u);
  EXPECT_EQ(nordland_report.dropped_out_of_range, 0u);
  EXPECT_EQ(nordland.refs[0], (std::vector<int>{0, 1}));
  EXPECT_EQ(nordland.refs[2759], (std::vector<int>{27589, 27590, 27591}));
  for (std::size_t q = 0; q < nordland.num_queries(); ++q)
    for (int r : nordland.refs[q]) EXPECT_LE(std::abs(r - static_cast<int>(10 * q)), 1) << q;

  // Tokyo247 has 18 unsorted lists (counted with numpy: list != sorted(set(list))).
  GroundTruthLoadReport tokyo;
  load_ground_truth_file(root / "Tokyo247/ground_truth_new.npy", 0, &tokyo);
  EXPECT_EQ(tokyo.reordered_lists, 18u);

  const GroundTruth corridor = load_ground_truth_file(root / "corridor/ground_truth_new.npy", 111);
  EXPECT_TRUE(corridor.contains(50, 52));
  EXPECT_FALSE(corridor.contains(50, 53));
  EXPECT_FALSE(corridor.contains(5000, 0));
}

TEST(GroundTruthShared, CorridorDatasetFilesAreTheTwoFrameWindow) {
  VPRBENCH_REQUIRE_SHARED(dir, "datasets/corridor");
  for (const char* file : {"ground_truth_new.npy", "ground_truth_new.vprbench_original.npy", "ground_truth.csv"}) {
    SCOPED_TRACE(file);
    GroundTruthLoadReport report;
    const GroundTruth gt = load_ground_truth_file(dir / file, 111, &report);
    ASSERT_EQ(gt.num_queries(), 111u);
    EXPECT_EQ(report.dropped_out_of_range, 0u);
    EXPECT_EQ(report.reordered_lists, 0u);
    for (int q = 0; q < 111; ++q) {
      std::vector<int> expected;
      for (int r = std::max(0, q - 2); r <= std::min(110, q + 2); ++r) expected.push_back(r);
      EXPECT_EQ(gt.refs[static_cast<std::size_t>(q)], expected) << q;
    }
  }
  EXPECT_EQ(find_ground_truth_file(dir), dir / "ground_truth_new.npy");
}

// ---- hand-made files ----

void write_text(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

void write_int_npy(const fs::path& file, const std::string& descr, const std::string& shape, const void* data,
                   std::size_t bytes) {
  const std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': " + shape + ", }\n";
  std::string out("\x93NUMPY\x01", 7);
  out.push_back('\0');
  out.push_back(static_cast<char>(header.size()));
  out.push_back('\0');
  out += header;
  out.append(static_cast<const char*>(data), bytes);
  write_text(file, out);
}

std::string error_of(const fs::path& file, std::size_t num_refs = 0) {
  try {
    load_ground_truth_file(file, num_refs);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(GroundTruthCsv, ListsTrueNegativesAndCleaning) {
  TempDir dir;
  const fs::path file = dir.path() / "ground_truth.csv";
  write_text(file, "query,refs\r\n0,3 1 3\r\n1,-1\r\n2,\r\n3,9 12 -4\r\n\r\n");
  GroundTruthLoadReport report;
  const GroundTruth gt = load_ground_truth_file(file, 10, &report);
  ASSERT_EQ(gt.num_queries(), 4u);
  EXPECT_EQ(gt.refs[0], (std::vector<int>{1, 3}));
  EXPECT_TRUE(gt.is_true_negative(1));
  EXPECT_TRUE(gt.is_true_negative(2));
  EXPECT_EQ(gt.refs[3], (std::vector<int>{9}));
  EXPECT_EQ(gt.num_true_negatives(), 2u);
  EXPECT_EQ(report.dropped_out_of_range, 2u);   // 12 and -4
  EXPECT_EQ(report.reordered_lists, 1u);        // "3 1 3"
  EXPECT_TRUE(report.emptied_queries.empty());  // query 3 keeps 9
  // R unknown: only the negative is recognised as wrong.
  const GroundTruth unknown = load_ground_truth_file(file, 0, &report);
  EXPECT_EQ(unknown.refs[3], (std::vector<int>{9, 12}));
  EXPECT_EQ(report.dropped_out_of_range, 1u);
}

// A query whose every ref is out of range becomes a true negative; that changes the metrics, so the
// report names it (and the warning says so), unlike a list that merely loses some refs or says -1.
TEST(GroundTruthCsv, QueriesThatLoseEveryRefAreNamed) {
  TempDir dir;
  const fs::path file = dir.path() / "ground_truth.csv";
  write_text(file, "query,refs\n0,0\n1,5 6\n2,-1\n3,\n4,1 9\n5,-3\n6,7\n7,8\n8,9\n9,10\n10,11\n");
  GroundTruthLoadReport report;
  const GroundTruth gt = load_ground_truth_file(file, 4, &report);
  EXPECT_TRUE(gt.is_true_negative(1));
  EXPECT_EQ(report.dropped_out_of_range, 9u);  // 5 6, 9, -3, and 7..11
  EXPECT_EQ(report.emptied_queries, (std::vector<std::size_t>{1, 5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(ground_truth_cleaning_warning(report, 4),
            file.string() +
                ": dropped 9 ground-truth ref indices outside 0..3; 7 queries lost every ref and now count as true "
                "negatives (new places): 1, 5, 6, 7, 8, ... (7 in all)");
  // One query, and R not known yet: only the negative is dropped.
  load_ground_truth_file(file, 0, &report);
  EXPECT_EQ(report.emptied_queries, (std::vector<std::size_t>{5}));
  EXPECT_EQ(ground_truth_cleaning_warning(report, 0),
            file.string() +
                ": dropped 1 ground-truth ref indices below 0; 1 query lost every ref and now counts as a true "
                "negative (new place): 5");
  write_text(file, "query,refs\n0,0\n1,-1\n");
  load_ground_truth_file(file, 4, &report);
  EXPECT_EQ(ground_truth_cleaning_warning(report, 4), "");
}

TEST(GroundTruthCsv, BadFilesNameTheFileAndTheProblem) {
  TempDir dir;
  const std::pair<const char*, const char*> cases[] = {
      {"q,refs\n0,1\n", "expected the header 'query,refs'"},
      {"", "empty file"},
      {"query,refs\n1,1\n", "query 0 missing (line 2 has query 1"},
      {"query,refs\n0,1\n0,2\n", "query 0 appears twice (lines 2 and 3)"},
      // Blank lines count: line numbers are the file's, as an editor shows them.
      {"query,refs\n0,1\n1,2\n\n1,3\n", "query 1 appears twice (lines 3 and 5)"},
      {"query,refs\n0,1\n1,2\n3,1\n", "query 2 missing (line 4 has query 3"},
      {"query,refs\n-1,1\n", "line 2: query -1 is negative"},
      {"query,refs\n0,1 x\n", "ref 'x' is not an integer"},
      {"query,refs\nzero,1\n", "query 'zero' is not an integer"},
      {"query,refs\n0 1\n", "expected 'query,refs'"},
      {"query,refs\n", "no queries"},
  };
  int i = 0;
  for (const auto& [text, expected] : cases) {
    const fs::path file = dir.path() / ("gt" + std::to_string(i++) + ".csv");
    write_text(file, text);
    const std::string msg = error_of(file);
    EXPECT_NE(msg.find(file.string() + ": "), std::string::npos) << msg;
    EXPECT_NE(msg.find(expected), std::string::npos) << text << " -> " << msg;
  }
  EXPECT_NE(error_of(dir.path() / "missing.csv").find("does not exist"), std::string::npos);
  write_text(dir.path() / "gt.txt", "query,refs\n0,1\n");
  EXPECT_NE(error_of(dir.path() / "gt.txt").find("unknown ground-truth format"), std::string::npos);
}

TEST(GroundTruthNpy, PlainIntegerArrays) {
  TempDir dir;
  const std::int64_t one[4] = {2, -1, 7, 0};
  write_int_npy(dir.path() / "one.npy", "<i8", "(4,)", one, sizeof(one));
  GroundTruthLoadReport report;
  const GroundTruth a = load_ground_truth_file(dir.path() / "one.npy", 5, &report);
  ASSERT_EQ(a.num_queries(), 4u);
  EXPECT_EQ(a.refs[0], (std::vector<int>{2}));
  EXPECT_TRUE(a.is_true_negative(1));
  EXPECT_TRUE(a.is_true_negative(2));  // 7 >= R: dropped, counted
  EXPECT_EQ(report.dropped_out_of_range, 1u);
  EXPECT_EQ(report.emptied_queries, (std::vector<std::size_t>{2}));
  EXPECT_EQ(a.refs[3], (std::vector<int>{0}));

  // (Q, K) with -1 padding, as int32.
  const std::int32_t padded[6] = {4, 1, -1, -1, -1, -1};
  write_int_npy(dir.path() / "padded.npy", "<i4", "(3, 2)", padded, sizeof(padded) - 2 * sizeof(std::int32_t));
  const std::int32_t padded3[6] = {4, 1, 3, -1, -1, -1};
  write_int_npy(dir.path() / "padded3.npy", "<i4", "(3, 2)", padded3, sizeof(padded3));
  const GroundTruth b = load_ground_truth_file(dir.path() / "padded3.npy", 0, &report);
  EXPECT_EQ(b.refs[0], (std::vector<int>{1, 4}));
  EXPECT_EQ(b.refs[1], (std::vector<int>{3}));
  EXPECT_TRUE(b.is_true_negative(2));
  EXPECT_EQ(report.dropped_out_of_range, 0u);
  EXPECT_EQ(report.reordered_lists, 1u);
  EXPECT_NE(error_of(dir.path() / "padded.npy").find("truncated npy data"), std::string::npos);

  const double halves[2] = {1.0, 2.5};
  write_int_npy(dir.path() / "float.npy", "<f8", "(2,)", halves, sizeof(halves));
  EXPECT_NE(error_of(dir.path() / "float.npy").find("row 1: array value 2.5"), std::string::npos)
      << error_of(dir.path() / "float.npy");
  const std::uint8_t flags[2] = {1, 0};
  write_int_npy(dir.path() / "bool.npy", "|b1", "(2,)", flags, sizeof(flags));
  EXPECT_NE(error_of(dir.path() / "bool.npy").find("not integer ref indices"), std::string::npos);
  write_int_npy(dir.path() / "3d.npy", "|u1", "(1, 1, 2)", flags, sizeof(flags));
  EXPECT_NE(error_of(dir.path() / "3d.npy").find("3-d"), std::string::npos);
}

TEST(GroundTruthNpy, ObjectArraysWithListsTuplesAndNdarrays) {
  if (!fs::exists("/usr/bin/python3") || std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 with numpy not found; skipping";
  TempDir dir;
  const std::string script =
      "import sys, numpy as np\n"
      "d = sys.argv[1]\n"
      "g = np.empty((5, 2), dtype=object)\n"
      "rows = [[2, 1, 2], (4,), np.array([7, 3], dtype=np.int64), [-1], np.array([5.0, 6.0])]\n"
      "for i, r in enumerate(rows): g[i, 0] = i; g[i, 1] = r\n"
      "np.save(d + '/gt.npy', g, allow_pickle=True)\n"
      "bad = np.empty((1, 3), dtype=object); bad[0, 0] = 0; bad[0, 1] = [1]; bad[0, 2] = 2\n"
      "np.save(d + '/bad_shape.npy', bad, allow_pickle=True)\n"
      "s = np.empty((1, 2), dtype=object); s[0, 0] = 0; s[0, 1] = ['a']\n"
      "np.save(d + '/strings.npy', s, allow_pickle=True)\n";
  std::ofstream(dir.path() / "make.py") << script;
  ASSERT_EQ(std::system(
                ("/usr/bin/python3 '" + (dir.path() / "make.py").string() + "' '" + dir.path().string() + "'").c_str()),
            0);
  GroundTruthLoadReport report;
  const GroundTruth gt = load_ground_truth_file(dir.path() / "gt.npy", 7, &report);
  ASSERT_EQ(gt.num_queries(), 5u);
  EXPECT_EQ(gt.refs[0], (std::vector<int>{1, 2}));
  EXPECT_EQ(gt.refs[1], (std::vector<int>{4}));
  EXPECT_EQ(gt.refs[2], (std::vector<int>{3}));  // 7 >= R
  EXPECT_TRUE(gt.is_true_negative(3));
  EXPECT_EQ(gt.refs[4], (std::vector<int>{5, 6}));
  EXPECT_EQ(report.dropped_out_of_range, 1u);
  EXPECT_EQ(report.reordered_lists, 1u);  // [2, 1, 2]; [7, 3] keeps only 3, which is in order
  EXPECT_TRUE(report.emptied_queries.empty());
  EXPECT_NE(error_of(dir.path() / "bad_shape.npy").find("not VPR-Bench ground truth"), std::string::npos);
  EXPECT_NE(error_of(dir.path() / "strings.npy").find("row 0: ground-truth list holds something other"),
            std::string::npos)
      << error_of(dir.path() / "strings.npy");
}

TEST(GroundTruthFind, PrefersNpyThenCsv) {
  TempDir dir;
  EXPECT_THROW(find_ground_truth_file(dir.path()), Error);
  write_text(dir.path() / "ground_truth.csv", "query,refs\n0,0\n");
  EXPECT_EQ(find_ground_truth_file(dir.path()), dir.path() / "ground_truth.csv");
  const std::int64_t one[1] = {0};
  write_int_npy(dir.path() / "ground_truth_new.npy", "<i8", "(1,)", one, sizeof(one));
  EXPECT_EQ(find_ground_truth_file(dir.path()), dir.path() / "ground_truth_new.npy");
  try {
    find_ground_truth_file(dir.path() / "nothing");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no ground-truth file"), std::string::npos);
  }
}

}  // namespace
}  // namespace vprbench
