#pragma once
#include <filesystem>

#include <opencv2/core.hpp>

namespace vprbench {

// Reads an image as 8-bit BGR (what cv2.imread gives the original). Throws vprbench::Error naming the file
// when it is missing or cannot be decoded: never skips it (the original's skip shifts every later query).
cv::Mat read_image_bgr(const std::filesystem::path& file);

}  // namespace vprbench
