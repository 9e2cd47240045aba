#include "vprbench/io/image_io.h"

#include <opencv2/imgcodecs.hpp>

#include "vprbench/core/error.h"

namespace vprbench {

cv::Mat read_image_bgr(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw Error(file.string() + ": image file does not exist");
  cv::Mat image = cv::imread(file.string(), cv::IMREAD_COLOR);
  if (image.empty()) throw Error(file.string() + ": cannot decode image (corrupt or unsupported format)");
  return image;
}

}  // namespace vprbench
