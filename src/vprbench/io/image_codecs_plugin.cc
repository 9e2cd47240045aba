// libvprbench_imgcodecs.so: the one file linking OpenCV's imgcodecs, whose ~140 dependent libraries take
// about 0.15 s to load. image_codecs.cc dlopens it on first use (image_codecs_plugin_api.h).
#include <opencv2/imgcodecs.hpp>

#include "vprbench/io/image_codecs_plugin_api.h"

namespace vprbench {
namespace {

const char* imgcodecs_plugin_version() { return CV_VERSION; }

bool imgcodecs_plugin_decode_bgr(const unsigned char* bytes, std::size_t size, cv::Mat* out, std::string* error) {
  try {
    const cv::Mat buffer(1, static_cast<int>(size), CV_8U, const_cast<unsigned char*>(bytes));
    *out = cv::imdecode(buffer, cv::IMREAD_COLOR);
    return true;
  } catch (const cv::Exception& e) {
    *error = e.what();
    return false;
  }
}

bool imgcodecs_plugin_encode(const char* ext, const cv::Mat& image, const std::vector<int>& params,
                             std::vector<unsigned char>* out, std::string* error) {
  try {
    return cv::imencode(ext, image, *out, params);
  } catch (const cv::Exception& e) {
    *error = e.what();
    return false;
  }
}

}  // namespace
}  // namespace vprbench

extern "C" const vprbench::ImgcodecsPluginApi* vprbench_imgcodecs_plugin_api() {
  using namespace vprbench;
  static const ImgcodecsPluginApi api{kImgcodecsPluginAbi, imgcodecs_plugin_version, imgcodecs_plugin_decode_bgr,
                                      imgcodecs_plugin_encode};
  return &api;
}
