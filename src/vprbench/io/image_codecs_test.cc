// Decoding without linking imgcodecs: every pixel equal to cv::imdecode(IMREAD_COLOR)'s (the oracle, linked by the
// test binary only), the common JPEGs and PNGs taken by the native path, the rest handed to the plugin; PNG
// encoding round-trips; imencode's bytes through the plugin; the CLI binary links no imgcodecs.
#include "vprbench/io/image_codecs.h"

#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <functional>

#include <jpeglib.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<unsigned char>;

cv::Mat oracle_decode(const Bytes& bytes) {
  return cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8U, const_cast<unsigned char*>(bytes.data())),
                      cv::IMREAD_COLOR);
}

// Whether two images are the same size, type and bytes.
::testing::AssertionResult same_pixels(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type())
    return ::testing::AssertionFailure() << "size/type " << a.cols << "x" << a.rows << " t" << a.type() << " vs "
                                         << b.cols << "x" << b.rows << " t" << b.type();
  for (int y = 0; y < a.rows; ++y)
    if (std::memcmp(a.ptr(y), b.ptr(y), a.cols * a.elemSize()) != 0)
      return ::testing::AssertionFailure() << "row " << y << " differs";
  return ::testing::AssertionSuccess();
}

// decode_image_bgr gives imdecode's pixels, and the native path takes the file (or, with native = false,
// leaves it to the plugin).
void expect_as_imdecode(const Bytes& bytes, bool native, const std::string& what) {
  SCOPED_TRACE(what);
  const cv::Mat expected = oracle_decode(bytes);
  ASSERT_FALSE(expected.empty());
  EXPECT_TRUE(same_pixels(decode_image_bgr(bytes.data(), bytes.size()), expected));
  const cv::Mat own = decode_image_bgr_native(bytes.data(), bytes.size());
  EXPECT_EQ(!own.empty(), native);
  if (!own.empty()) {
    EXPECT_TRUE(same_pixels(own, expected));
  }
}

Bytes file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

// A textured colour image (gradients, noise and edges, so chroma subsampling and the IDCT matter).
cv::Mat test_image(int width, int height, int seed = 1) {
  cv::Mat image(height, width, CV_8UC3);
  cv::RNG rng(seed);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      image.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<unsigned char>((x * 7 + y * 3) & 255),
                    static_cast<unsigned char>(((x / 4 + y / 4) % 2) * 200 + rng.uniform(0, 50)),
                    static_cast<unsigned char>(rng.uniform(0, 256)));
  return image;
}

Bytes imencode_bytes(const std::string& ext, const cv::Mat& image, const std::vector<int>& params = {}) {
  Bytes bytes;
  EXPECT_TRUE(cv::imencode(ext, image, bytes, params));
  return bytes;
}

// A PNG written directly with libpng, for the kinds imencode never writes (palette, 1-bit, interlaced).
struct TestPng {
  TestPng(int w, int h, int bits, int type, bool adam7 = false)
      : width(w), height(h), bit_depth(bits), color_type(type), interlaced(adam7) {}
  int width, height, bit_depth, color_type;
  bool interlaced;
  std::vector<png_color> palette;
  std::vector<png_byte> palette_alpha;  // tRNS for a palette
};

void test_png_write(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<Bytes*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}

Bytes write_test_png(const TestPng& spec, const std::function<int(int, int, int)>& sample) {
  Bytes out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    ADD_FAILURE() << "libpng failed writing the test PNG";
    png_destroy_write_struct(&png, &info);
    return {};
  }
  png_set_write_fn(png, &out, test_png_write, nullptr);
  png_set_IHDR(png, info, spec.width, spec.height, spec.bit_depth, spec.color_type,
               spec.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!spec.palette.empty()) png_set_PLTE(png, info, spec.palette.data(), static_cast<int>(spec.palette.size()));
  if (!spec.palette_alpha.empty())
    png_set_tRNS(png, info, spec.palette_alpha.data(), static_cast<int>(spec.palette_alpha.size()), nullptr);
  png_write_info(png, info);
  const int channels = spec.color_type == PNG_COLOR_TYPE_GRAY         ? 1
                       : spec.color_type == PNG_COLOR_TYPE_GRAY_ALPHA ? 2
                       : spec.color_type == PNG_COLOR_TYPE_RGB        ? 3
                       : spec.color_type == PNG_COLOR_TYPE_RGB_ALPHA  ? 4
                                                                      : 1;
  const int bits_per_pixel = channels * spec.bit_depth;
  const std::size_t row_bytes = (static_cast<std::size_t>(spec.width) * bits_per_pixel + 7) / 8;
  std::vector<Bytes> rows(spec.height, Bytes(row_bytes, 0));
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x)
      for (int c = 0; c < channels; ++c) {
        const int v = sample(x, y, c) & ((1 << spec.bit_depth) - 1);
        const std::size_t bit = (static_cast<std::size_t>(x) * channels + c) * spec.bit_depth;
        if (spec.bit_depth == 16) {
          rows[y][bit / 8] = static_cast<png_byte>(v >> 8);
          rows[y][bit / 8 + 1] = static_cast<png_byte>(v & 255);
        } else {
          rows[y][bit / 8] |= static_cast<png_byte>(v << (8 - spec.bit_depth - bit % 8));
        }
      }
  std::vector<png_bytep> pointers;
  for (auto& row : rows) pointers.push_back(row.data());
  png_write_image(png, pointers.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

int test_sample(int x, int y, int c) { return x * 37 + y * 101 + c * 59 + (x * y) % 13; }

TEST(ImageCodecs, SharedDatasetsDecodeAsImdecodeNatively) {
  VPRBENCH_REQUIRE_SHARED(datasets, "datasets");
  int checked = 0;
  for (const char* name : {"corridor", "gardenspoint_day_cohog_thumbs"}) {
    if (!fs::is_directory(datasets / name)) GTEST_SKIP() << (datasets / name).string() << " not found; skipping";
    for (const auto& entry : fs::recursive_directory_iterator(datasets / name)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".jpg" && ext != ".png") continue;
      expect_as_imdecode(file_bytes(entry.path()), true, entry.path().string());
      ++checked;
    }
  }
  EXPECT_EQ(checked, 222 + 400);  // every image of both sets (ls | wc -l)
}

// A JPEG written with libjpeg directly: `configure` sets the compression up after jpeg_set_defaults, and
// `row_at(y)` gives each scanline of `components` samples per pixel in `in_space`.
Bytes write_libjpeg(int width, int height, int components, J_COLOR_SPACE in_space,
                    const std::function<void(jpeg_compress_struct&)>& configure,
                    const std::function<JSAMPROW(int)>& row_at) {
  jpeg_compress_struct cinfo{};
  jpeg_error_mgr errors{};
  cinfo.err = jpeg_std_error(&errors);
  jpeg_create_compress(&cinfo);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&cinfo, &buffer, &size);
  cinfo.image_width = width;
  cinfo.image_height = height;
  cinfo.input_components = components;
  cinfo.in_color_space = in_space;
  jpeg_set_defaults(&cinfo);
  configure(cinfo);
  jpeg_start_compress(&cinfo, TRUE);
  while (cinfo.next_scanline < cinfo.image_height) {
    JSAMPROW row = row_at(static_cast<int>(cinfo.next_scanline));
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  Bytes out(buffer, buffer + size);
  jpeg_destroy_compress(&cinfo);
  std::free(buffer);
  return out;
}

// For what OpenCV 4.6's imencode cannot ask for: luma sampling factors (h, v) with chroma at 1x1 (2x2 = 4:2:0,
// 1x1 = 4:4:4, ...), and the RGB colour space (Adobe transform 0).
Bytes write_sampled_jpeg(const cv::Mat& bgr, int h, int v, bool progressive, J_COLOR_SPACE space = JCS_YCbCr) {
  return write_libjpeg(
      bgr.cols, bgr.rows, 3, JCS_EXT_BGR,
      [&](jpeg_compress_struct& cinfo) {
        jpeg_set_colorspace(&cinfo, space);
        jpeg_set_quality(&cinfo, 90, TRUE);
        cinfo.comp_info[0].h_samp_factor = h;
        cinfo.comp_info[0].v_samp_factor = v;
        if (progressive) jpeg_simple_progression(&cinfo);
      },
      [&](int y) { return const_cast<unsigned char*>(bgr.ptr(y)); });
}

TEST(ImageCodecs, JpegQualitiesSamplingsProgressiveAndGreyDecodeAsImdecode) {
  const cv::Mat image = test_image(161, 97);
  for (int quality : {50, 95})
    for (int progressive : {0, 1})
      expect_as_imdecode(
          imencode_bytes(".jpg", image, {cv::IMWRITE_JPEG_QUALITY, quality, cv::IMWRITE_JPEG_PROGRESSIVE, progressive}),
          true, "imencode q" + std::to_string(quality) + " progressive " + std::to_string(progressive));
  for (const auto& [h, v] : std::vector<std::pair<int, int>>{{2, 2}, {1, 1}, {2, 1}, {1, 2}, {4, 1}})
    for (bool progressive : {false, true}) {
      const std::string what =
          "luma " + std::to_string(h) + "x" + std::to_string(v) + (progressive ? " progressive" : "");
      expect_as_imdecode(write_sampled_jpeg(image, h, v, progressive), true, what);
      expect_as_imdecode(write_sampled_jpeg(image(cv::Rect(0, 0, 17, 5)).clone(), h, v, progressive), true,
                         what + ", 17x5");
    }
  expect_as_imdecode(write_sampled_jpeg(image, 1, 1, false, JCS_RGB), true, "RGB colour space");
  cv::Mat grey;
  cv::extractChannel(image, grey, 1);
  expect_as_imdecode(imencode_bytes(".jpg", grey), true, "grey JPEG");
  expect_as_imdecode(imencode_bytes(".jpg", grey, {cv::IMWRITE_JPEG_PROGRESSIVE, 1}), true, "grey progressive");
  expect_as_imdecode(imencode_bytes(".jpg", image, {cv::IMWRITE_JPEG_OPTIMIZE, 1, cv::IMWRITE_JPEG_RST_INTERVAL, 3}),
                     true, "optimised Huffman, restart markers");
}

TEST(ImageCodecs, OddSizesDecodeAsImdecode) {
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(17, 5), cv::Size(5, 17), cv::Size(2, 1)}) {
    const std::string what = std::to_string(size.width) + "x" + std::to_string(size.height);
    const cv::Mat image = test_image(size.width, size.height, size.width);
    expect_as_imdecode(imencode_bytes(".jpg", image), true, what + " JPEG");
    expect_as_imdecode(imencode_bytes(".png", image), true, what + " PNG");
  }
}

TEST(ImageCodecs, PngKindsDecodeAsImdecode) {
  const cv::Mat image = test_image(23, 11);
  cv::Mat grey, bgra, grey16, bgr16;
  cv::extractChannel(image, grey, 2);
  cv::cvtColor(image, bgra, cv::COLOR_BGR2BGRA);
  for (int y = 0; y < bgra.rows; ++y)
    for (int x = 0; x < bgra.cols; ++x) bgra.at<cv::Vec4b>(y, x)[3] = static_cast<unsigned char>(x * 11);
  image.convertTo(bgr16, CV_16UC3, 257.0, 3);
  grey.convertTo(grey16, CV_16U, 250.0, 7);
  expect_as_imdecode(imencode_bytes(".png", image), true, "RGB");
  expect_as_imdecode(imencode_bytes(".png", grey), true, "grey");
  expect_as_imdecode(imencode_bytes(".png", bgra), true, "RGBA");
  expect_as_imdecode(imencode_bytes(".png", bgr16), true, "16-bit RGB");
  expect_as_imdecode(imencode_bytes(".png", grey16), true, "16-bit grey");
  expect_as_imdecode(imencode_bytes(".png", image, {cv::IMWRITE_PNG_COMPRESSION, 9}), true, "level 9");

  const int w = 19, h = 7;
  expect_as_imdecode(write_test_png({w, h, 8, PNG_COLOR_TYPE_GRAY_ALPHA}, test_sample), true, "grey + alpha");
  expect_as_imdecode(write_test_png({w, h, 16, PNG_COLOR_TYPE_GRAY_ALPHA}, test_sample), true, "16-bit grey + alpha");
  expect_as_imdecode(write_test_png({w, h, 16, PNG_COLOR_TYPE_RGB_ALPHA}, test_sample), true, "16-bit RGBA");
  for (int bits : {1, 2, 4})
    expect_as_imdecode(write_test_png({w, h, bits, PNG_COLOR_TYPE_GRAY}, test_sample), true,
                       std::to_string(bits) + "-bit grey");
  expect_as_imdecode(write_test_png({w, h, 8, PNG_COLOR_TYPE_RGB, true}, test_sample), true, "interlaced RGB");
  expect_as_imdecode(write_test_png({w, h, 1, PNG_COLOR_TYPE_GRAY, true}, test_sample), true, "interlaced 1-bit");
  expect_as_imdecode(write_test_png({w, h, 8, PNG_COLOR_TYPE_RGB_ALPHA, true}, test_sample), true, "interlaced RGBA");

  std::vector<png_color> palette;
  for (int i = 0; i < 16; ++i)
    palette.push_back(
        {static_cast<png_byte>(i * 16), static_cast<png_byte>(255 - i * 9), static_cast<png_byte>(i * 5)});
  TestPng indexed{w, h, 4, PNG_COLOR_TYPE_PALETTE};
  indexed.palette = palette;
  expect_as_imdecode(write_test_png(indexed, test_sample), true, "4-bit palette");
  indexed.bit_depth = 8;
  expect_as_imdecode(write_test_png(indexed, [](int x, int y, int) { return (x + y) % 16; }), true, "8-bit palette");
  indexed.palette_alpha = {0, 128, 255, 7};
  expect_as_imdecode(write_test_png(indexed, [](int x, int y, int) { return (x * y) % 16; }), true,
                     "palette with tRNS");
  indexed.interlaced = true;
  expect_as_imdecode(write_test_png(indexed, [](int x, int y, int) { return (x * 3 + y) % 16; }), true,
                     "interlaced palette");
}

TEST(ImageCodecs, BmpCmykAndExifGoToThePluginAndDecodeAsImdecode) {
  const cv::Mat image = test_image(13, 9);
  expect_as_imdecode(imencode_bytes(".bmp", image), false, "BMP");
  // An APP1 Exif segment with orientation 6 (rotate 90 degrees clockwise), inserted after SOI: imdecode
  // turns the image, so the plugin must decode it.
  Bytes jpeg = imencode_bytes(".jpg", image);
  const Bytes exif = {0xFF, 0xE1, 0x00, 0x22, 'E',  'x',  'i',  'f',  0, 0,  // APP1, length 34, "Exif\0\0"
                      'M',  'M',  0x00, 0x2A, 0x00, 0x00, 0x00, 0x08,        // big-endian TIFF header, IFD at 8
                      0x00, 0x01,                                            // one entry
                      0x01, 0x12, 0x00, 0x03, 0x00, 0x00, 0x00, 0x01,        // Orientation, SHORT, count 1
                      0x00, 0x06, 0x00, 0x00,                                // value 6
                      0x00, 0x00, 0x00, 0x00};                               // no next IFD
  jpeg.insert(jpeg.begin() + 2, exif.begin(), exif.end());
  ASSERT_EQ(oracle_decode(jpeg).rows, image.cols);  // the oracle did rotate it: the segment is read as meant
  expect_as_imdecode(jpeg, false, "Exif orientation 6");
}

// A 4-component JPEG (CMYK, or YCCK with `ycck`) written with libjpeg: imencode writes none.
Bytes write_cmyk_jpeg(int width, int height, bool ycck) {
  Bytes row(static_cast<std::size_t>(width) * 4);
  return write_libjpeg(
      width, height, 4, JCS_CMYK,
      [&](jpeg_compress_struct& cinfo) { jpeg_set_colorspace(&cinfo, ycck ? JCS_YCCK : JCS_CMYK); },
      [&](int y) {
        for (int x = 0; x < width; ++x)
          for (int c = 0; c < 4; ++c) row[x * 4 + c] = static_cast<unsigned char>(test_sample(x, y, c));
        return row.data();
      });
}

TEST(ImageCodecs, CmykAndYcckJpegsGoToThePluginAndDecodeAsImdecode) {
  expect_as_imdecode(write_cmyk_jpeg(21, 9, false), false, "CMYK JPEG");
  expect_as_imdecode(write_cmyk_jpeg(21, 9, true), false, "YCCK JPEG");
}

TEST(ImageCodecs, TruncatedAndCorruptJpegGiveImdecodesPixels) {
  const cv::Mat image = test_image(160, 120);
  for (int progressive : {0, 1}) {
    const Bytes whole = imencode_bytes(".jpg", image, {cv::IMWRITE_JPEG_PROGRESSIVE, progressive});
    for (std::size_t keep : {whole.size() / 2, whole.size() - 2, whole.size() * 3 / 4}) {
      const Bytes cut(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(keep));
      ::testing::internal::CaptureStderr();  // libjpeg's warnings, printed by OpenCV's decoder
      const cv::Mat expected = oracle_decode(cut);
      const cv::Mat got = decode_image_bgr(cut.data(), cut.size());
      const cv::Mat own = decode_image_bgr_native(cut.data(), cut.size());
      ::testing::internal::GetCapturedStderr();
      SCOPED_TRACE("progressive " + std::to_string(progressive) + ", " + std::to_string(keep) + " bytes");
      EXPECT_TRUE(same_pixels(got, expected));
      EXPECT_TRUE(own.empty());  // a warning sends it to the plugin
    }
    Bytes corrupt = whole;
    for (std::size_t i = corrupt.size() / 2; i < corrupt.size() / 2 + 40; ++i) corrupt[i] ^= 0x5A;
    ::testing::internal::CaptureStderr();
    const cv::Mat expected = oracle_decode(corrupt);
    const cv::Mat got = decode_image_bgr(corrupt.data(), corrupt.size());
    ::testing::internal::GetCapturedStderr();
    EXPECT_TRUE(same_pixels(got, expected)) << "corrupt entropy data, progressive " << progressive;
  }
}

TEST(ImageCodecs, GarbageAndEmptyGiveAnEmptyImageAsImdecode) {
  const Bytes garbage = {0xFF, 0xD8, 0xFF, 0x00, 0x12, 0x34, 0x56, 0x78, 0x9A};
  const Bytes png_garbage = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 1, 2, 3, 4, 5, 6, 7, 8};
  const Bytes noise = {'h', 'e', 'l', 'l', 'o'};
  for (const Bytes* bytes : {&garbage, &png_garbage, &noise}) {
    ::testing::internal::CaptureStderr();
    EXPECT_TRUE(decode_image_bgr(bytes->data(), bytes->size()).empty());
    EXPECT_TRUE(oracle_decode(*bytes).empty());
    ::testing::internal::GetCapturedStderr();
  }
  const unsigned char nothing = 0;
  EXPECT_TRUE(decode_image_bgr(&nothing, 0).empty());
}

TEST(ImageCodecs, EncodePngRoundTripsToTheSamePixels) {
  const cv::Mat image = test_image(37, 21, 5);
  cv::Mat grey, bgra;
  cv::extractChannel(image, grey, 0);
  cv::cvtColor(image, bgra, cv::COLOR_BGR2BGRA);
  for (int y = 0; y < bgra.rows; ++y)
    for (int x = 0; x < bgra.cols; ++x) bgra.at<cv::Vec4b>(y, x)[3] = static_cast<unsigned char>(y * 12);
  const cv::Mat view = image(cv::Rect(3, 2, 17, 5));  // not continuous
  for (int level : {-1, 0, 3, 9}) {
    SCOPED_TRACE("level " + std::to_string(level));
    for (const PngRowFilter filter : {PngRowFilter::kAdaptive, PngRowFilter::kUp}) {
      for (const cv::Mat* m : std::vector<const cv::Mat*>{&image, &grey, &view}) {
        const Bytes png = encode_png(*m, level, filter);
        const cv::Mat back = cv::imdecode(png, cv::IMREAD_UNCHANGED);
        EXPECT_TRUE(same_pixels(back, m->clone()));
      }
      const cv::Mat back = cv::imdecode(encode_png(bgra, level, filter), cv::IMREAD_UNCHANGED);
      EXPECT_TRUE(same_pixels(back, bgra));
    }
  }
  EXPECT_EQ(testing::error_of([] { encode_png(cv::Mat(2, 2, CV_32F), 3); }),
            "PNG encoding: needs a non-empty 8-bit image of 1, 3 or 4 channels");
  EXPECT_EQ(testing::error_of([&] { encode_png(image, 10); }), "PNG encoding: compression level 10 is not -1 or 0-9");
}

TEST(ImageCodecs, EncodeImageGivesImencodesBytes) {
  const cv::Mat image = test_image(29, 13, 9);
  EXPECT_EQ(encode_image(".jpg", image, {cv::IMWRITE_JPEG_QUALITY, 95}),
            imencode_bytes(".jpg", image, {cv::IMWRITE_JPEG_QUALITY, 95}));
  EXPECT_EQ(encode_image(".bmp", image, {}), imencode_bytes(".bmp", image));
  EXPECT_EQ(encode_image(".png", image, {cv::IMWRITE_PNG_COMPRESSION, 3}),
            imencode_bytes(".png", image, {cv::IMWRITE_PNG_COMPRESSION, 3}));
  const std::string error = testing::error_of([&] { encode_image(".nope", image, {}); });
  EXPECT_EQ(error.rfind("cannot encode the image as .nope: ", 0), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

// Libraries that live in plugins (core/plugin_paths.h) and must not be loaded by every command: OpenCV's
// imgcodecs, libmatio and HDF5 (libvprbench_mat.so), libcurl (libvprbench_http.so).
TEST(ImageCodecs, TheCliBinaryLinksNoImgcodecsMatioOrCurl) {
  const Bytes binary = file_bytes(testing::vprbench_binary());
  ASSERT_FALSE(binary.empty());
  for (const std::string needle : {"libopencv_imgcodecs.so", "libmatio.so", "libhdf5", "libcurl.so"})
    EXPECT_EQ(std::search(binary.begin(), binary.end(), needle.begin(), needle.end()), binary.end()) << needle;
}

TEST(ImageCodecs, AMissingPluginIsOneLineNamingTheImageAndThePlugin) {
  testing::TempDir dir;
  const fs::path bmp = dir.path() / "a.bmp";
  ASSERT_TRUE(cv::imwrite(bmp.string(), test_image(16, 16)));
  const fs::path missing = dir.path() / "no-plugin.so";
  ::setenv("VPRBENCH_IMGCODECS_PLUGIN", missing.c_str(), 1);
  const testing::CliResult r = testing::run_cli(
      "encode --technique hog --images " + bmp.string() + " --out " + (dir.path() / "o.npy").string(), dir.path());
  ::unsetenv("VPRBENCH_IMGCODECS_PLUGIN");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find(bmp.string() + ": decoding this image needs OpenCV's imgcodecs: libvprbench_imgcodecs.so"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(missing.string() + ": not found"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vprbench
