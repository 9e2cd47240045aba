#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"
#include "vprbench/technique/cnn/projection.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::cnn {
namespace {

// numpy itself is the oracle: /usr/bin/python3 writes np.random.seed(s); randn(...) to a .npy.
std::optional<NpyArray> numpy_randn(const std::filesystem::path& dir, int seed, int rows, int cols) {
  if (!std::filesystem::exists("/usr/bin/python3")) return std::nullopt;
  const auto out = dir / "randn.npy";
  const std::string cmd = "/usr/bin/python3 -c \"import numpy as np; np.random.seed(" + std::to_string(seed) +
                          "); np.save('" + out.string() + "', np.random.randn(" + std::to_string(rows) + ", " +
                          std::to_string(cols) + "))\" 2>/dev/null";
  if (std::system(cmd.c_str()) != 0 || !std::filesystem::exists(out)) return std::nullopt;
  return read_npy(out);
}

TEST(NumpyLegacyRandom, MatchesNumpyRandnBitForBit) {
  testing::TempDir tmp;
  const auto want = numpy_randn(tmp.path(), 0, 7, 1001);  // odd count: the cached second value matters
  if (!want) GTEST_SKIP() << "/usr/bin/python3 with numpy not available";
  NumpyLegacyRandom rng(0);
  for (std::size_t i = 0; i < want->size(); ++i) ASSERT_EQ(rng.gauss(), want->as_double(i)) << i;
}

TEST(GaussianProjection, IsNumpysMatrixAndSumsCopies) {
  testing::TempDir tmp;
  const auto wide = numpy_randn(tmp.path(), 5, 4, 30);
  if (!wide) GTEST_SKIP() << "/usr/bin/python3 with numpy not available";
  const LinearMap one = gaussian_projection(4, 30, 5);
  const LinearMap three = gaussian_projection(4, 10, 5, 3);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 30; ++c) {
      EXPECT_FLOAT_EQ(one.matrix.at<float>(r, c), static_cast<float>(wide->as_double(r * 30 + c)));
      if (c < 10) {
        const double sum =
            wide->as_double(r * 30 + c) + wide->as_double(r * 30 + c + 10) + wide->as_double(r * 30 + c + 20);
        EXPECT_FLOAT_EQ(three.matrix.at<float>(r, c), static_cast<float>(sum));
      }
    }
  // Projecting x once by the summed matrix = projecting [x x x] by the wide one.
  cv::Mat x(1, 10, CV_32F), xxx(1, 30, CV_32F);
  for (int i = 0; i < 30; ++i) xxx.at<float>(0, i) = x.at<float>(0, i % 10) = static_cast<float>(i % 10) - 4.5f;
  EXPECT_LT(cv::norm(three.apply(x), one.apply(xxx), cv::NORM_INF), 1e-4);
}

TEST(LinearMapFile, MatrixBiasAndMean) {
  testing::TempDir tmp;
  // y = A x + b with A = [[1, 2], [0, -1], [3, 1]], b = [1, 0, -2]; mean m = [1, 1].
  const float ab[] = {1, 2, 1, 0, -1, 0, 3, 1, -2};
  const float a[] = {1, 2, 0, -1, 3, 1};
  const float m[] = {1, 1};
  write_npy(tmp.path() / "ab.npy", ab, {3, 3});
  write_npy(tmp.path() / "a.npy", a, {3, 2});
  write_npy(tmp.path() / "m.npy", m, {2});
  cv::Mat x = (cv::Mat_<float>(1, 2) << 2, 5);
  const cv::Mat y1 = read_linear_map((tmp.path() / "ab.npy").string(), "", 2).apply(x);
  const cv::Mat want1 = (cv::Mat_<float>(1, 3) << 13, -5, 9);
  EXPECT_EQ(cv::norm(y1, want1), 0.0);
  const cv::Mat y2 = read_linear_map((tmp.path() / "a.npy").string(), (tmp.path() / "m.npy").string(), 2).apply(x);
  const cv::Mat want2 = (cv::Mat_<float>(1, 3) << 9, -4, 7);  // A (x - m)
  EXPECT_EQ(cv::norm(y2, want2), 0.0);
  EXPECT_THROW(read_linear_map((tmp.path() / "a.npy").string(), "", 5), Error);
  try {
    read_linear_map((tmp.path() / "a.npy").string(), "", 5);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("a.npy: PCA/projection has shape (3, 2)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vprbench::cnn
