// Decoding as OpenCV 4.6's imgcodecs decodes, without linking it: the settings below are those of its
// grfmt_jpeg.cpp / grfmt_png.cpp readers for cv::IMREAD_COLOR, on the same libjpeg-turbo and libpng, so the
// pixels are the same. The native paths take only what they are sure of: any libjpeg / libpng warning or error
// (a damaged file, whose filled-in rows and messages are OpenCV's own) and any case they leave out send the
// bytes to cv::imdecode in the plugin instead, which then gives exactly what it gives today.
#include "vprbench/io/image_codecs.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>

// jpeglib.h needs <cstdio> (FILE) and <cstddef> first.
#include <jpeglib.h>

#include "vprbench/core/error.h"
#include "vprbench/core/plugin_paths.h"
#include "vprbench/io/image_codecs_plugin_api.h"

namespace vprbench {

namespace {

// --- the plugin -------------------------------------------------------------------------------------------------

constexpr const char* kImgcodecsPluginFile = "libvprbench_imgcodecs.so";

struct LoadedImgcodecsPlugin {
  const ImgcodecsPluginApi* api = nullptr;
  std::string why_not;  // when api is null: the paths tried and what dlopen said
};

std::once_flag imgcodecs_plugin_once;
LoadedImgcodecsPlugin imgcodecs_plugin_state;

// $VPRBENCH_IMGCODECS_PLUGIN (that file only), or beside the executable, or in the build folder (core/plugin_paths.h).
PluginSearch imgcodecs_plugin_search() {
  return {"VPRBENCH_IMGCODECS_PLUGIN", kImgcodecsPluginFile, /*env_only=*/true};
}

void load_imgcodecs_plugin() {
  const PluginApiLookup found =
      load_plugin_api(imgcodecs_plugin_search(), "vprbench_imgcodecs_plugin_api", kImgcodecsPluginAbi);
  imgcodecs_plugin_state.api = static_cast<const ImgcodecsPluginApi*>(found.api);
  if (!found.api)
    imgcodecs_plugin_state.why_not = std::string(kImgcodecsPluginFile)
                                         .append(" (OpenCV's imgcodecs) could not be loaded: ")
                                         .append(found.tried)
                                         .append(" (set VPRBENCH_IMGCODECS_PLUGIN=FILE)");
}

const ImgcodecsPluginApi& imgcodecs_api(const char* needed_for) {
  std::call_once(imgcodecs_plugin_once, load_imgcodecs_plugin);
  if (!imgcodecs_plugin_state.api)
    throw Error(std::string(needed_for).append(": ").append(imgcodecs_plugin_state.why_not));
  return *imgcodecs_plugin_state.api;
}

// OpenCV's messages span lines; errors here are one line.
std::string imgcodecs_one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

cv::Mat imgcodecs_plugin_decode(const unsigned char* bytes, std::size_t size) {
  const ImgcodecsPluginApi& api = imgcodecs_api("decoding this image needs OpenCV's imgcodecs");
  cv::Mat out;
  std::string error;
  if (!api.decode_bgr(bytes, size, &out, &error)) return {};  // imdecode gives nothing either
  return out;
}

// --- sizes imdecode refuses (loadsave.cpp validateInputImageSize) -----------------------------------------------

// OpenCV's limits, unless its environment variables change them (then every decode goes through OpenCV).
bool within_imdecode_limits(std::uint64_t width, std::uint64_t height) {
  static const bool limits_overridden = std::getenv("OPENCV_IO_MAX_IMAGE_WIDTH") ||
                                        std::getenv("OPENCV_IO_MAX_IMAGE_HEIGHT") ||
                                        std::getenv("OPENCV_IO_MAX_IMAGE_PIXELS");
  constexpr std::uint64_t kMaxSide = 1 << 20, kMaxPixels = 1 << 30;
  return !limits_overridden && width > 0 && height > 0 && width <= kMaxSide && height <= kMaxSide &&
         width * height <= kMaxPixels;
}

// --- JPEG ---------------------------------------------------------------------------------------------------

struct CodecJpegErrors {
  jpeg_error_mgr pub;
  std::jmp_buf jump;
  int warnings = 0;
};

void codec_jpeg_error_exit(j_common_ptr cinfo) {
  std::longjmp(reinterpret_cast<CodecJpegErrors*>(cinfo->err)->jump, 1);
}

// Level -1 is a warning (corrupt data, a premature end): counted, never printed; OpenCV prints its own when
// the plugin decodes the file again.
void codec_jpeg_emit_message(j_common_ptr cinfo, int level) {
  if (level < 0) ++reinterpret_cast<CodecJpegErrors*>(cinfo->err)->warnings;
}

void codec_jpeg_output_message(j_common_ptr) {}

bool decode_jpeg_native(const unsigned char* bytes, std::size_t size, cv::Mat& out) {
  jpeg_decompress_struct cinfo{};
  CodecJpegErrors errors;
  cinfo.err = jpeg_std_error(&errors.pub);
  errors.pub.error_exit = codec_jpeg_error_exit;
  errors.pub.emit_message = codec_jpeg_emit_message;
  errors.pub.output_message = codec_jpeg_output_message;
  if (setjmp(errors.jump)) {
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, bytes, static_cast<unsigned long>(size));
  jpeg_save_markers(&cinfo, JPEG_APP0 + 1, 0xffff);
  bool native = jpeg_read_header(&cinfo, TRUE) == JPEG_HEADER_OK;
  // An APP1 segment may hold Exif, whose orientation imdecode applies: OpenCV's reading of it decides.
  for (jpeg_saved_marker_ptr m = cinfo.marker_list; native && m; m = m->next)
    if (m->marker == JPEG_APP0 + 1) native = false;
  // OpenCV reads 4-channel (CMYK / YCCK) JPEGs as CMYK and converts them itself.
  native = native && cinfo.num_components != 4 &&
           (cinfo.jpeg_color_space == JCS_GRAYSCALE || cinfo.jpeg_color_space == JCS_YCbCr ||
            cinfo.jpeg_color_space == JCS_RGB) &&
           within_imdecode_limits(cinfo.image_width, cinfo.image_height);
  if (native) {
    // What OpenCV asks for in colour mode (BGR straight from libjpeg-turbo's colour converter); DCT method and
    // upsampling stay libjpeg's defaults, as OpenCV leaves them.
    cinfo.out_color_space = JCS_EXT_BGR;
    cinfo.out_color_components = 3;
    out.create(static_cast<int>(cinfo.image_height), static_cast<int>(cinfo.image_width), CV_8UC3);
    jpeg_start_decompress(&cinfo);
    native = static_cast<int>(cinfo.output_width) == out.cols && static_cast<int>(cinfo.output_height) == out.rows &&
             cinfo.output_components == 3;
    while (native && cinfo.output_scanline < cinfo.output_height) {
      constexpr JDIMENSION kRowsPerCall = 16;
      JSAMPROW rows[kRowsPerCall];
      const JDIMENSION n = std::min(kRowsPerCall, cinfo.output_height - cinfo.output_scanline);
      for (JDIMENSION i = 0; i < n; ++i) rows[i] = out.ptr<unsigned char>(static_cast<int>(cinfo.output_scanline + i));
      if (jpeg_read_scanlines(&cinfo, rows, n) == 0) native = false;
    }
    if (native) jpeg_finish_decompress(&cinfo);
  }
  native = native && errors.warnings == 0;
  jpeg_destroy_decompress(&cinfo);
  return native;
}

// --- PNG ----------------------------------------------------------------------------------------------------

struct CodecPngSource {
  const unsigned char* bytes;
  std::size_t size;
  std::size_t pos = 0;
  int warnings = 0;
};

void codec_png_read(png_structp png, png_bytep out, png_size_t n) {
  auto* source = static_cast<CodecPngSource*>(png_get_io_ptr(png));
  if (n > source->size - source->pos) png_error(png, "PNG input buffer is incomplete");
  std::memcpy(out, source->bytes + source->pos, n);
  source->pos += n;
}

void codec_png_read_error(png_structp png, png_const_charp) { png_longjmp(png, 1); }

void codec_png_read_warning(png_structp png, png_const_charp) {
  ++static_cast<CodecPngSource*>(png_get_error_ptr(png))->warnings;
}

bool decode_png_native(const unsigned char* bytes, std::size_t size, cv::Mat& out) {
  CodecPngSource source{bytes, size};
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &source, codec_png_read_error, codec_png_read_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  png_infop end_info = png_create_info_struct(png);
  std::vector<png_bytep> rows;
  if (!info || !end_info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, &end_info);
    return false;
  }
  png_set_read_fn(png, &source, codec_png_read);
  png_read_info(png, info);
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
  png_get_IHDR(png, info, &width, &height, &bit_depth, &color_type, nullptr, nullptr, nullptr);
  bool native = within_imdecode_limits(width, height) && (bit_depth <= 8 || bit_depth == 16);
#ifdef PNG_INFO_eXIf
  // OpenCV may read an eXIf chunk's orientation: its reading decides.
  native = native && !png_get_valid(png, info, PNG_INFO_eXIf);
#endif
  if (native) {
    // The transformations OpenCV's PNG reader asks for when decoding to 8-bit, 3 channels.
    if (bit_depth == 16) png_set_strip_16(png);
    png_set_strip_alpha(png);
    if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if ((color_type & PNG_COLOR_MASK_COLOR) == 0 && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (color_type & PNG_COLOR_MASK_COLOR)
      png_set_bgr(png);
    else
      png_set_gray_to_rgb(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    native = png_get_channels(png, info) == 3 && png_get_bit_depth(png, info) == 8 &&
             png_get_rowbytes(png, info) == static_cast<png_size_t>(width) * 3;
  }
  if (native) {
    out.create(static_cast<int>(height), static_cast<int>(width), CV_8UC3);
    rows.resize(height);
    for (png_uint_32 y = 0; y < height; ++y) rows[y] = out.ptr<unsigned char>(static_cast<int>(y));
    png_read_image(png, rows.data());
    png_read_end(png, end_info);
    native = source.warnings == 0;
  }
  png_destroy_read_struct(&png, &info, &end_info);
  return native;
}

struct CodecPngSink {
  std::vector<unsigned char>* out;
  std::string error;
};

void codec_png_write(png_structp png, png_bytep data, png_size_t n) {
  auto* sink = static_cast<CodecPngSink*>(png_get_io_ptr(png));
  sink->out->insert(sink->out->end(), data, data + n);
}

void codec_png_flush(png_structp) {}

void codec_png_write_error(png_structp png, png_const_charp message) {
  static_cast<CodecPngSink*>(png_get_error_ptr(png))->error = message ? message : "libpng error";
  png_longjmp(png, 1);
}

void codec_png_write_warning(png_structp, png_const_charp) {}

}  // namespace

cv::Mat decode_image_bgr_native(const unsigned char* bytes, std::size_t size) {
  // The signatures imdecode chooses its decoder by.
  static constexpr unsigned char kJpegSignature[] = {0xFF, 0xD8, 0xFF};
  static constexpr unsigned char kPngSignature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  cv::Mat out;
  if (size >= sizeof kJpegSignature && std::memcmp(bytes, kJpegSignature, sizeof kJpegSignature) == 0) {
    if (decode_jpeg_native(bytes, size, out)) return out;
  } else if (size >= sizeof kPngSignature && std::memcmp(bytes, kPngSignature, sizeof kPngSignature) == 0) {
    if (decode_png_native(bytes, size, out)) return out;
  }
  return {};
}

cv::Mat decode_image_bgr(const unsigned char* bytes, std::size_t size) {
  if (cv::Mat out = decode_image_bgr_native(bytes, size); !out.empty()) return out;
  return imgcodecs_plugin_decode(bytes, size);
}

std::vector<unsigned char> encode_png(const cv::Mat& image, int compression_level, PngRowFilter filter) {
  const int channels = image.channels();
  if (image.depth() != CV_8U || !(channels == 1 || channels == 3 || channels == 4) || image.empty())
    throw Error("PNG encoding: needs a non-empty 8-bit image of 1, 3 or 4 channels");
  if (compression_level < -1 || compression_level > 9)
    throw Error(std::string("PNG encoding: compression level ")
                    .append(std::to_string(compression_level))
                    .append(" is not -1 or 0-9"));
  const cv::Mat pixels = image.isContinuous() ? image : image.clone();
  std::vector<unsigned char> out;
  CodecPngSink sink{&out, {}};
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, codec_png_write_error, codec_png_write_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  std::vector<png_bytep> rows(static_cast<std::size_t>(pixels.rows));
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw Error(
        std::string("PNG encoding failed: ").append(sink.error.empty() ? "libpng could not start" : sink.error));
  }
  png_set_write_fn(png, &sink, codec_png_write, codec_png_flush);
  if (compression_level < 0) {
    // cv::imencode(".png")'s default: tuned for speed.
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_set_compression_level(png, Z_BEST_SPEED);
    png_set_compression_strategy(png, Z_RLE);
  } else {
    png_set_compression_level(png, compression_level);
    if (filter == PngRowFilter::kUp) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  }
  const int color_type = channels == 1   ? PNG_COLOR_TYPE_GRAY
                         : channels == 3 ? PNG_COLOR_TYPE_RGB
                                         : PNG_COLOR_TYPE_RGB_ALPHA;
  png_set_IHDR(png, info, static_cast<png_uint_32>(pixels.cols), static_cast<png_uint_32>(pixels.rows), 8, color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (channels > 1) png_set_bgr(png);
  for (int y = 0; y < pixels.rows; ++y) rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(pixels.ptr(y));
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::vector<unsigned char> encode_image(const std::string& ext, const cv::Mat& image, const std::vector<int>& params) {
  const std::string needed_for = std::string("encoding an image as ").append(ext).append(" needs OpenCV's imgcodecs");
  const ImgcodecsPluginApi& api = imgcodecs_api(needed_for.c_str());
  std::vector<unsigned char> out;
  std::string error;
  if (!api.encode(ext.c_str(), image, params, &out, &error))
    throw Error(std::string("cannot encode the image as ")
                    .append(ext)
                    .append(error.empty() ? "" : ": ")
                    .append(imgcodecs_one_line(error)));
  return out;
}

}  // namespace vprbench
