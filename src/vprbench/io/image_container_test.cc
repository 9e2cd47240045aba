// The container check read before decoding: the size from the header and whether the file is whole, for
// every cut of real encoder output, never reading past the end.
#include "vprbench/io/image_container.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "vprbench/testing/blank_png.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;

// A 37 x 23 image with detail, so that the JPEG's entropy-coded data holds stuffed FF 00 bytes.
std::vector<unsigned char> encoded(const std::string& ext, const std::vector<int>& params = {}) {
  cv::Mat image(23, 37, CV_8UC3);
  cv::randu(image, 0, 256);
  std::vector<unsigned char> bytes;
  EXPECT_TRUE(cv::imencode(ext, image, bytes, params));
  return bytes;
}

ImageContainer inspect(const std::vector<unsigned char>& bytes) {
  return inspect_image_container(bytes.data(), bytes.size());
}

TEST(ImageContainer, WholeFilesGiveTheirFormatAndSize) {
  for (const auto& [ext, format] : {std::pair{".jpg", "JPEG"}, {".png", "PNG"}, {".bmp", "BMP"}}) {
    const ImageContainer c = inspect(encoded(ext));
    EXPECT_EQ(c.format, format);
    EXPECT_EQ(c.width, 37u) << ext;
    EXPECT_EQ(c.height, 23u) << ext;
    EXPECT_EQ(c.damage, "") << ext;
  }
  const ImageContainer progressive = inspect(encoded(".jpg", {cv::IMWRITE_JPEG_PROGRESSIVE, 1}));
  EXPECT_EQ(progressive.width, 37u);
  EXPECT_EQ(progressive.damage, "");
}

TEST(ImageContainer, EveryCutOfEveryFormatIsDamaged) {
  for (const auto& [ext, params] : {std::pair{std::string(".jpg"), std::vector<int>{}},
                                    {".jpg", {cv::IMWRITE_JPEG_PROGRESSIVE, 1}},
                                    {".png", {}},
                                    {".bmp", {}}}) {
    const auto whole = encoded(ext, params);
    for (std::size_t size = 8; size < whole.size(); ++size) {  // 8: the longest signature (PNG)
      // A copy of exactly `size` bytes, so that a read past the end is the sanitizer's to catch.
      const std::vector<unsigned char> cut(whole.begin(), whole.begin() + static_cast<long>(size));
      const ImageContainer c = inspect(cut);
      ASSERT_NE(c.damage, "") << ext << " cut to " << size << " of " << whole.size() << " bytes";
      EXPECT_EQ(c.damage.rfind("truncated " + c.format + ": ", 0), 0u) << c.damage;
    }
  }
}

TEST(ImageContainer, BytesAfterTheJpegEndMarkerAreIgnored) {
  // Padding zeros and appended data (thumbnails, "motion photo" video) follow EOI in real files.
  auto bytes = encoded(".jpg");
  bytes.insert(bytes.end(), 64, 0);
  EXPECT_EQ(inspect(bytes).damage, "");
  bytes.insert(bytes.end(), {0xFF, 0xD8, 0x12, 0x34});
  EXPECT_EQ(inspect(bytes).damage, "");
}

TEST(ImageContainer, UnknownBytesHaveNoFormat) {
  const std::vector<unsigned char> text{'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'};
  EXPECT_EQ(inspect(text).format, "");
  EXPECT_EQ(inspect_image_container(text.data(), 0).format, "");
}

TEST(ImageContainer, HugePngSizeComesFromItsHeader) {
  testing::TempDir dir;
  const fs::path file = dir.path() / "huge.png";
  testing::write_blank_png(file, 25000, 25000);
  EXPECT_LT(fs::file_size(file), 1'000'000u);
  std::ifstream in(file, std::ios::binary);
  const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in), {}};
  const ImageContainer c = inspect(bytes);
  EXPECT_EQ(c.format, "PNG");
  EXPECT_EQ(c.width, 25000u);
  EXPECT_EQ(c.height, 25000u);
  EXPECT_EQ(c.damage, "");
}

TEST(ImageContainer, BlankPngWriterMakesADecodablePng) {
  // The huge test image's writer, checked on a size that is cheap to decode.
  testing::TempDir dir;
  const fs::path file = dir.path() / "blank.png";
  testing::write_blank_png(file, 301, 203);
  const cv::Mat image = cv::imread(file.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 301);
  EXPECT_EQ(image.rows, 203);
  EXPECT_EQ(cv::countNonZero(image.reshape(1)), 0);
}

TEST(ImageContainer, SharedCorridorImagesAreWhole) {
  VPRBENCH_REQUIRE_SHARED(dir, "datasets/corridor/query");
  std::size_t checked = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in), {}};
    const ImageContainer c = inspect(bytes);
    EXPECT_EQ(c.damage, "") << entry.path();
    EXPECT_EQ(c.width, 160u) << entry.path();
    EXPECT_EQ(c.height, 120u) << entry.path();
    ++checked;
  }
  EXPECT_GT(checked, 100u);
}

}  // namespace
}  // namespace vprbench
