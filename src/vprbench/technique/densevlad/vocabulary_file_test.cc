#include "vprbench/technique/densevlad/vocabulary_file.h"

#include <cstring>
#include <fstream>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::densevlad {
namespace {

DenseVladModel small_model(bool with_whitening = true) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> uniform(-1, 1);
  DenseVladModel m;
  m.sift.bin_sizes = {3, 5};
  m.sift.step = 3;
  m.sift.image_width = 64;
  m.sift.image_height = 48;
  m.centroids = cv::Mat(3, 128, CV_32F);
  for (int i = 0; i < m.centroids.rows; ++i)
    for (int j = 0; j < 128; ++j) m.centroids.at<float>(i, j) = uniform(rng);
  if (with_whitening) {
    m.whitening.mean = cv::Mat(1, 3 * 128, CV_32F);
    m.whitening.components = cv::Mat(2, 3 * 128, CV_32F);
    for (int j = 0; j < 3 * 128; ++j) {
      m.whitening.mean.at<float>(j) = uniform(rng);
      m.whitening.components.at<float>(0, j) = uniform(rng);
      m.whitening.components.at<float>(1, j) = uniform(rng);
    }
    m.whitening.eigenvalues = {2.5f, 0.25f};
  }
  m.provenance = R"({"seed":1})";
  return m;
}

void write_bytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

std::string error_of(const std::filesystem::path& file) {
  try {
    read_vocabulary(file);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(VocabularyFile, RoundTrip) {
  testing::TempDir dir;
  const auto file = dir.path() / "v.dvlad";
  const DenseVladModel m = small_model();
  write_vocabulary(file, m);
  const DenseVladModel r = read_vocabulary(file);
  EXPECT_EQ(r.sift.bin_sizes, m.sift.bin_sizes);
  EXPECT_EQ(r.sift.step, 3);
  EXPECT_EQ(r.sift.image_width, 64);
  EXPECT_EQ(r.sift.image_height, 48);
  EXPECT_FLOAT_EQ(static_cast<float>(r.sift.magnif), static_cast<float>(m.sift.magnif));
  EXPECT_EQ(r.sift.root_sift, true);
  EXPECT_EQ(r.provenance, m.provenance);
  EXPECT_EQ(cv::norm(r.centroids, m.centroids, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(r.whitening.mean, m.whitening.mean, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(r.whitening.components, m.whitening.components, cv::NORM_INF), 0);
  EXPECT_EQ(r.whitening.eigenvalues, m.whitening.eigenvalues);
  EXPECT_EQ(r.output_dims(), 2);
  // Writing what was read gives the same bytes.
  EXPECT_EQ(model_bytes(r), model_bytes(m));
}

TEST(VocabularyFile, RoundTripWithoutWhitening) {
  testing::TempDir dir;
  const auto file = dir.path() / "v.dvlad";
  write_vocabulary(file, small_model(false));
  const DenseVladModel r = read_vocabulary(file);
  EXPECT_TRUE(r.whitening.empty());
  EXPECT_EQ(r.output_dims(), 3 * 128);
}

// The file's layout, as docs/densevlad.md states it: the magic, then version 1, 128, K, P as uint32.
TEST(VocabularyFile, HeaderLayoutIsAsDocumented) {
  const std::string bytes = model_bytes(small_model());
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(0, 8), "VPRBDVLD");
  std::uint32_t header[4];
  std::memcpy(header, bytes.data() + 8, sizeof header);
  EXPECT_EQ(header[0], 1u);
  EXPECT_EQ(header[1], 128u);
  EXPECT_EQ(header[2], 3u);
  EXPECT_EQ(header[3], 2u);
}

TEST(VocabularyFile, MissingFileSaysHowToMakeOne) {
  testing::TempDir dir;
  const std::string message = error_of(dir.path() / "none.dvlad");
  EXPECT_NE(message.find("none.dvlad"), std::string::npos) << message;
  EXPECT_NE(message.find("train-vocabulary"), std::string::npos) << message;
}

TEST(VocabularyFile, CorruptFilesGiveOneClearLine) {
  testing::TempDir dir;
  const auto file = dir.path() / "bad.dvlad";
  const std::string good = model_bytes(small_model());
  struct Case {
    std::string name, bytes, expected;
  };
  std::string bad_version = good;
  bad_version[8] = 7;
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x40;
  std::string bad_words = good;
  std::uint32_t zero = 0;
  std::memcpy(bad_words.data() + 16, &zero, 4);
  std::string huge_pca = good;
  std::uint32_t huge = 1u << 30;
  std::memcpy(huge_pca.data() + 20, &huge, 4);
  const std::vector<Case> cases = {
      {"empty", "", "bad magic"},
      {"text", "hello world, not a vocabulary", "bad magic"},
      {"version", bad_version, "version 7 is not supported"},
      {"words", bad_words, "word count 0"},
      {"pca", huge_pca, "exceed the VLAD size"},
      {"header only", good.substr(0, 30), "truncated"},
      {"truncated", good.substr(0, good.size() - 100), "truncated"},
      {"trailing", good + "xx", "2 unexpected trailing bytes"},
      {"flipped", flipped, "checksum mismatch"},
  };
  for (const auto& c : cases) {
    write_bytes(file, c.bytes);
    const std::string message = error_of(file);
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
    EXPECT_NE(message.find("bad.dvlad"), std::string::npos) << c.name << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << c.name;
  }
}

TEST(VocabularyFile, RejectsNonFiniteValuesAndBadEigenvalues) {
  testing::TempDir dir;
  const auto file = dir.path() / "nan.dvlad";
  DenseVladModel m = small_model();
  m.centroids.at<float>(1, 2) = std::numeric_limits<float>::quiet_NaN();
  write_vocabulary(file, m);  // a valid checksum over bad values
  EXPECT_NE(error_of(file).find("visual words holds NaN"), std::string::npos) << error_of(file);
  DenseVladModel z = small_model();
  z.whitening.eigenvalues[1] = 0;
  write_vocabulary(file, z);
  EXPECT_NE(error_of(file).find("not positive"), std::string::npos) << error_of(file);
}

}  // namespace
}  // namespace vprbench::densevlad
