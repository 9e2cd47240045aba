// invariance.csv: the header, one row per set x technique x axis x step in document order, numbers that read
// back exactly (NaN as "nan"), quoted names, and one clear error naming the file and the line.
#include "vprbench/results/invariance_csv.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/testing/invariance_sample.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::results {
namespace {

namespace fs = std::filesystem;

const char* const kHeader =
    "set,technique,axis,unit,value,label,same,different,margin,same_raw,different_raw,same_missing,"
    "different_missing";

void expect_same(double a, double b, const std::string& what) {
  if (std::isnan(a))
    EXPECT_TRUE(std::isnan(b)) << what << ": " << b;
  else
    EXPECT_EQ(a, b) << what;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

TEST(InvarianceCsv, RoundTripKeepsEveryRow) {
  const InvarianceDocument d = testing::sample_invariance_document();
  testing::TempDir dir;
  const fs::path file = dir.path() / "invariance.csv";
  write_invariance_csv(d, file);
  const auto rows = read_invariance_csv(file);

  std::size_t k = 0;
  for (const auto& run : d.runs)
    for (const auto& axis : run.axes)
      for (std::size_t i = 0; i < axis.points.size(); ++i, ++k) {
        ASSERT_LT(k, rows.size());
        const std::string where = "row " + std::to_string(k);
        const InvarianceCsvRow& row = rows[k];
        const InvariancePoint& p = axis.points[i];
        EXPECT_EQ(row.set, run.set) << where;
        EXPECT_EQ(row.technique, run.technique.name) << where;
        EXPECT_EQ(row.axis, axis.axis) << where;
        EXPECT_EQ(row.unit, axis.unit) << where;
        expect_same(p.value, row.point.value, where + " value");
        EXPECT_EQ(row.point.label, p.label) << where;
        expect_same(p.same, row.point.same, where + " same");
        expect_same(p.different, row.point.different, where + " different");
        expect_same(p.margin, row.point.margin, where + " margin");
        expect_same(p.same_raw, row.point.same_raw, where + " same_raw");
        expect_same(p.different_raw, row.point.different_raw, where + " different_raw");
        EXPECT_EQ(row.point.same_missing, p.same_missing) << where;
        EXPECT_EQ(row.point.different_missing, p.different_missing) << where;
        EXPECT_TRUE(row.point.same_image.empty() && row.point.different_image.empty()) << where;
      }
  // 2 techniques x (10 + 5 + 4 steps on the first set, 15 on the second).
  EXPECT_EQ(k, 2u * (10 + 5 + 4 + 15));
  EXPECT_EQ(rows.size(), k);
}

TEST(InvarianceCsv, TextOfTheFile) {
  const InvarianceDocument d = testing::sample_invariance_document();
  testing::TempDir dir;
  write_invariance_csv(d, dir.path() / "i.csv");
  const std::string text = read_text(dir.path() / "i.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')), kHeader);
  // Row 1: HOG's yaw step 0: same 1, different 0.2, margin 1 - 0.29 (top different 0.2 + 0.01 * 9).
  std::istringstream lines(text);
  std::string header, first;
  std::getline(lines, header);
  std::getline(lines, first);
  EXPECT_EQ(first.rfind("corridor-variations,HOG,yaw,deg,0,yaw_0,1,0.2,", 0), 0u) << first;
  EXPECT_NE(text.find(",nan,"), std::string::npos);                          // the NaN raw score
  EXPECT_NE(text.find("\"label, with comma\""), std::string::npos);          // quoted
  EXPECT_NE(text.find("\"two\nlines\""), std::string::npos);                 // quoted across the line break
  EXPECT_NE(text.find("\"multilane, \"\"quoted\"\"\""), std::string::npos);  // quotes doubled
}

// Each bad file gives one Error naming the file and the line.
class InvarianceCsvBad : public ::testing::Test {
 protected:
  testing::TempDir dir;
  fs::path file = dir.path() / "invariance.csv";

  void expect_error(const std::string& text, const std::string& must_contain) {
    write(file, text);
    try {
      (void)read_invariance_csv(file);
      ADD_FAILURE() << "no error for: " << must_contain;
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(file.string() + ": "), std::string::npos) << what;
      EXPECT_NE(what.find(must_contain), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
};

TEST_F(InvarianceCsvBad, WrongHeader) {
  expect_error("set,technique,axis,value\nA,HOG,yaw,0\n", "line 1: expected the header set,technique,axis,unit");
}

TEST_F(InvarianceCsvBad, EmptyFile) { expect_error("", "empty file"); }

TEST_F(InvarianceCsvBad, BadNumber) {
  expect_error(std::string(kHeader) + "\nA,HOG,yaw,deg,0,l0,1,0,1,1,0,0,0\nA,HOG,yaw,deg,5,l1,0.9x,0,1,1,0,0,0\n",
               "line 3: same \"0.9x\" is not a number");
}

TEST_F(InvarianceCsvBad, EmptyNumber) {
  expect_error(std::string(kHeader) + "\nA,HOG,yaw,deg,,l0,1,0,1,1,0,0,0\n", "line 2: value \"\" is not a number");
}

TEST_F(InvarianceCsvBad, BadFlag) {
  expect_error(std::string(kHeader) + "\nA,HOG,yaw,deg,0,l0,1,0,1,1,0,2,0\n",
               "line 2: same_missing \"2\" is not 0 or 1");
}

TEST_F(InvarianceCsvBad, WrongFieldCount) {
  expect_error(std::string(kHeader) + "\nA,HOG,yaw,deg,0,l0,1,0,1,1,0,0\n", "line 2: expected 13 fields");
}

// The line named is where the record starts, counting the line breaks inside quoted cells before it.
TEST_F(InvarianceCsvBad, LineCountsQuotedLineBreaks) {
  expect_error(std::string(kHeader) + "\nA,HOG,yaw,deg,0,\"two\nlines\",1,0,1,1,0,0,0\nA,HOG,yaw,deg,1,x,1,0,1,1,0,0\n",
               "line 4: expected 13 fields");
}

TEST_F(InvarianceCsvBad, UnclosedQuote) {
  expect_error(std::string(kHeader) + "\nA,HOG,yaw,deg,0,\"open,1,0,1,1,0,0,0\n",
               "line 2: a quoted cell is not closed");
}

TEST(InvarianceCsv, ReadsCrlfAndBlankLines) {
  testing::TempDir dir;
  const fs::path file = dir.path() / "i.csv";
  write(file, std::string(kHeader) + "\r\nA,HOG,yaw,deg,2.5,l0,0.75,0.25,0.5,3,1,0,1\r\n\r\n");
  const auto rows = read_invariance_csv(file);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].point.value, 2.5);
  EXPECT_EQ(rows[0].point.same, 0.75);
  EXPECT_EQ(rows[0].point.different, 0.25);
  EXPECT_EQ(rows[0].point.margin, 0.5);
  EXPECT_EQ(rows[0].point.same_raw, 3);
  EXPECT_EQ(rows[0].point.different_raw, 1);
  EXPECT_FALSE(rows[0].point.same_missing);
  EXPECT_TRUE(rows[0].point.different_missing);
}

}  // namespace
}  // namespace vprbench::results
