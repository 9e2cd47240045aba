#pragma once
#include <cstdint>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace vprbench {

// About 100 megapixels: a 10000 x 10000 image, 300 MB decoded. A 25000 x 25000 PNG of a few hundred KB
// would otherwise cost 1.9 GB of memory per decoding thread.
inline constexpr std::uint64_t kDefaultMaxImagePixels = 100'000'000;

struct ImageReadOptions {
  // Decode a truncated image anyway (the decoder fills what is missing) instead of refusing it; the
  // DecodedImage says what was wrong, for the run's notes (`vprbench eval --allow-damaged-images`).
  bool allow_damaged = false;
  // Refuse images of more pixels than this, from the size in the header, before decoding (width x height).
  std::uint64_t max_pixels = kDefaultMaxImagePixels;
};

struct DecodedImage {
  cv::Mat bgr;         // 8-bit BGR (what cv2.imread gives the original)
  std::string damage;  // why the file is not whole ("truncated JPEG: ..."); empty when whole
};

// Reads an image file as 8-bit BGR. Throws vprbench::Error, one line naming the file and the true cause,
// when it cannot be opened (missing, a directory, permission denied, a symbolic-link loop), is not a
// JPEG, PNG or BMP, is larger than options.max_pixels, is truncated (unless options.allow_damaged), or
// cannot be decoded: never skips it (the original's skip shifts every later query).
DecodedImage read_image(const std::filesystem::path& file, const ImageReadOptions& options);

// read_image with the default options (damaged images refused), for callers with no notes to keep.
cv::Mat read_image_bgr(const std::filesystem::path& file);

}  // namespace vprbench
