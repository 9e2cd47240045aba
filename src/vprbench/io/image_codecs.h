#pragma once
// Image decoding and encoding without linking OpenCV's imgcodecs (whose ~140 dependent libraries cost every
// command about 0.15 s of start-up). The common cases run here on libjpeg-turbo and libpng with exactly the
// settings OpenCV 4.6 uses, so the pixels are OpenCV's; everything else goes to cv::imdecode / cv::imencode in
// the plugin libvprbench_imgcodecs.so (image_codecs_plugin_api.h), loaded on first use.
#include <cstddef>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vprbench {

// An encoded image as 8-bit BGR, bit-identical to cv::imdecode(bytes, cv::IMREAD_COLOR) of OpenCV 4.6; empty
// when it cannot be decoded (as imdecode's). Native for baseline and progressive JPEGs (grey, YCbCr, RGB) and
// for PNGs without an eXIf chunk, when libjpeg / libpng decode them without a warning; every other file (BMP,
// CMYK / YCCK, an APP1 (Exif) segment, whose orientation imdecode applies, a damaged file, whose warnings and
// filled-in rows are OpenCV's own) is decoded by the plugin. Throws vprbench::Error when that plugin is needed
// and cannot be loaded. Any thread.
cv::Mat decode_image_bgr(const unsigned char* bytes, std::size_t size);

// The PNG row filter: libpng's adaptive choice (it tries every filter on every row, most of the encoding time), or
// Up on every row (each byte minus the one above: as small on plots and photographs, four times faster).
enum class PngRowFilter { kAdaptive, kUp };

// A PNG of an 8-bit 1-channel (grey), 3-channel (BGR) or 4-channel (BGRA) image, with zlib level
// `compression_level` (0-9) and `filter`; -1 for cv::imencode(".png")'s default (level 1, the Sub filter,
// run-length strategy: fast; `filter` ignored). Decodes back to the same pixels; not byte-identical to OpenCV's
// file. Throws vprbench::Error for another type or when libpng fails.
std::vector<unsigned char> encode_png(const cv::Mat& image, int compression_level,
                                      PngRowFilter filter = PngRowFilter::kAdaptive);

// cv::imencode(ext, image, params), through the plugin: byte-identical to OpenCV's file. Throws
// vprbench::Error when OpenCV cannot encode it or the plugin cannot be loaded.
std::vector<unsigned char> encode_image(const std::string& ext, const cv::Mat& image, const std::vector<int>& params);

// decode_image_bgr's native path alone: empty when it leaves the bytes to the plugin (for tests of which files
// it takes).
cv::Mat decode_image_bgr_native(const unsigned char* bytes, std::size_t size);

}  // namespace vprbench
