#pragma once
// The boundary between vprbench and its OpenCV imgcodecs plugin (libvprbench_imgcodecs.so). libopencv_imgcodecs
// pulls in about 140 shared libraries (GDAL, gdcm, OpenEXR, poppler, ...) whose loading and static
// initialisation cost every command about 0.15 s of start-up, while vprbench reads only JPEG, PNG and BMP. So
// it is never linked into vprbench: image_codecs.cc decodes the common JPEGs and PNGs itself (libjpeg-turbo,
// libpng) and dlopens this plugin the first time something else is asked for (a BMP, a CMYK or Exif-rotated
// JPEG, a damaged file, an encoding other than PNG). Both sides are built by the same CMake project with the
// same compiler and the same libopencv_core, so cv::Mat and std::vector cross the boundary as they are; no
// exception does (cv::Exception's text comes back in `error`).
#include <cstddef>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vprbench {

// Bumped whenever the table below changes, so that a stale plugin is refused rather than called.
inline constexpr int kImgcodecsPluginAbi = 1;

struct ImgcodecsPluginApi {
  int abi = kImgcodecsPluginAbi;
  const char* (*version)() = nullptr;  // OpenCV's version ("4.6.0")
  // cv::imdecode(bytes, cv::IMREAD_COLOR) into *out (empty when OpenCV cannot decode it); false with *error set
  // when OpenCV threw.
  bool (*decode_bgr)(const unsigned char* bytes, std::size_t size, cv::Mat* out, std::string* error) = nullptr;
  // cv::imencode(ext, image, params) into *out; false when OpenCV refused (with *error set when it threw).
  bool (*encode)(const char* ext, const cv::Mat& image, const std::vector<int>& params, std::vector<unsigned char>* out,
                 std::string* error) = nullptr;
};

}  // namespace vprbench

// The plugin's one exported symbol.
extern "C" const vprbench::ImgcodecsPluginApi* vprbench_imgcodecs_plugin_api();
