// The block-written .npy is byte for byte what write_npy writes for the same matrix (the oracle: the whole-array
// writer that --save-scores used before).
#include "vprbench/io/npy_block_file.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "vprbench/io/atomic_file.h"
#include "vprbench/io/npy.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

std::string npy_block_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(NpyBlockFile, BlocksInAnyOrderMakeWriteNpysFile) {
  testing::TempDir dir;
  const std::size_t rows = 5, cols = 7;
  std::vector<double> values(rows * cols);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = 0.25 * static_cast<double>(i) - 3.0;
  const std::vector<float> as_float(values.begin(), values.end());
  write_npy(dir.path() / "whole.npy", as_float.data(), {rows, cols});
  {
    NpyBlockFile file(dir.path() / "scores" / "blocks.npy", rows, cols);
    // Three blocks, the last first: rows 2..5 x cols 3..7, rows 0..2 x all, rows 2..5 x cols 0..3.
    file.write_block(2, 5, 3, 7, values.data() + 2 * cols + 3, cols);
    file.write_block(0, 2, 0, 7, values.data(), cols);
    file.write_block(2, 5, 0, 3, values.data() + 2 * cols, cols);
    file.commit();
  }
  EXPECT_EQ(npy_block_bytes(dir.path() / "scores" / "blocks.npy"), npy_block_bytes(dir.path() / "whole.npy"));
  EXPECT_EQ(remove_temporary_files(dir.path()), 0u);
}

TEST(NpyBlockFile, WithoutCommitLeavesNothing) {
  testing::TempDir dir;
  {
    NpyBlockFile file(dir.path() / "x.npy", 2, 2);
    const double v[4] = {1, 2, 3, 4};
    file.write_block(0, 2, 0, 2, v, 2);
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.npy"));
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace vprbench
