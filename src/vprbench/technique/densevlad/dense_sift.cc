#include "vprbench/technique/densevlad/dense_sift.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/technique/densevlad/flat_dense_sift.h"

namespace vprbench::densevlad {

void DenseSiftOptions::check(const std::string& context) const {
  if (bin_sizes.empty()) throw Error(context + ": at least one SIFT bin size is needed");
  for (const int size : bin_sizes)
    if (size < 1 || size > 64) throw Error(context + ": SIFT bin size " + std::to_string(size) + " is outside 1..64");
  if (step < 1 || step > 64) throw Error(context + ": grid step " + std::to_string(step) + " is outside 1..64");
  if (image_width < 16 || image_height < 16 || image_width > 8192 || image_height > 8192)
    throw Error(context + ": image size " + std::to_string(image_width) + "x" + std::to_string(image_height) +
                " is outside 16..8192");
  const int largest = *std::max_element(bin_sizes.begin(), bin_sizes.end());
  // The largest descriptor (4 bins) plus the vl_phow offset of the smallest scale must fit in the image.
  const int smallest = *std::min_element(bin_sizes.begin(), bin_sizes.end());
  const int offset = static_cast<int>(std::floor(1.5 * (largest - smallest)));
  if (offset + 3 * smallest + 1 > std::min(image_width, image_height) ||
      3 * largest + 1 > std::min(image_width, image_height))
    throw Error(context + ": SIFT bin size " + std::to_string(largest) + " does not fit a " +
                std::to_string(image_width) + "x" + std::to_string(image_height) + " image");
}

std::vector<int> parse_bin_sizes(const std::string& text, const std::string& context) {
  std::vector<int> sizes;
  std::stringstream parts(text);
  std::string part;
  while (std::getline(parts, part, '/')) {
    int value = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size())
      throw Error(context + ": SIFT bin sizes must look like 4/6/8/10, got '" + text + "'");
    sizes.push_back(value);
  }
  if (sizes.empty()) throw Error(context + ": SIFT bin sizes must look like 4/6/8/10, got '" + text + "'");
  return sizes;
}

std::string format_bin_sizes(const std::vector<int>& sizes) {
  std::string out;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (i > 0) out += '/';
    out += std::to_string(sizes[i]);
  }
  return out;
}

cv::Mat prepare_grey_image(const cv::Mat& image, const DenseSiftOptions& options) {
  if (image.empty() || image.depth() != CV_8U) throw Error("densevlad: expected a non-empty 8-bit image");
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 1) {
    grey = image;
  } else {
    throw Error("densevlad: expected a grey or BGR image, got " + std::to_string(image.channels()) + " channels");
  }
  cv::Mat resized;
  cv::resize(grey, resized, cv::Size(options.image_width, options.image_height), 0, 0, cv::INTER_LINEAR);
  cv::Mat out;
  resized.convertTo(out, CV_32F, 1.0 / 255.0);
  return out;
}

int dense_sift_scale_offset(int bin_size, int max_bin_size) {
  // vl_phow's offset (0-based): centres of every scale coincide with those of the largest one.
  return static_cast<int>(std::floor(1.5 * (max_bin_size - bin_size)));
}

cv::Mat smooth_for_scale(const cv::Mat& grey, int bin_size, const DenseSiftOptions& options) {
  CV_Assert(grey.type() == CV_32F && grey.isContinuous());
  // vl_phow smooths each scale so that the sampling matches the bin size.
  const double sigma = std::sqrt(std::max(0.0, std::pow(bin_size / options.magnif, 2) - 0.25));
  cv::Mat smoothed;
  if (sigma > 0) {
    cv::GaussianBlur(grey, smoothed, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  } else {
    smoothed = grey;
  }
  if (!smoothed.isContinuous()) smoothed = smoothed.clone();
  return smoothed;
}

namespace {

// The descriptors of one scale, a few frame rows at a time: enough rows for an efficient sgemm in the
// sink, few enough to stay in cache.
void dense_sift_scale_blocks(const cv::Mat& grey, int bin_size, int offset, const DenseSiftOptions& options,
                             const std::function<void(const float* rows, int count)>& sink) {
  CV_Assert(grey.type() == CV_32F && grey.isContinuous());
  constexpr int kDims = FlatDenseSift::kDims;
  // One extractor and one block per thread, reused from scale to scale and image to image (see
  // FlatDenseSift::compute).
  thread_local FlatDenseSift sift;
  thread_local std::vector<float> block, norms;
  const cv::Mat smoothed = smooth_for_scale(grey, bin_size, options);
  sift.compute(smoothed.ptr<float>(), grey.cols, grey.rows, bin_size, options.step, offset, options.window_size);
  const int per_row = sift.frames_x();
  if (per_row == 0) return;
  const int capacity = std::max(per_row, 1024);
  block.resize(static_cast<std::size_t>(capacity) * kDims);
  norms.resize(per_row);
  int kept = 0;
  for (int r = 0; r < sift.frames_y(); ++r) {
    float* row = block.data() + static_cast<std::size_t>(kept) * kDims;
    sift.row(r, row, norms.data());
    // Flat patches have no meaningful orientation histogram; vl_phow zeroes them, we drop them so that
    // they do not add -c_k residuals to the VLAD vector (compacting the row in place).
    int row_kept = 0;
    for (int i = 0; i < per_row; ++i) {
      if (norms[i] < options.contrast_threshold) continue;
      float* dst = row + static_cast<std::size_t>(row_kept++) * kDims;
      if (dst != row + static_cast<std::size_t>(i) * kDims)
        std::copy(row + static_cast<std::size_t>(i) * kDims, row + static_cast<std::size_t>(i + 1) * kDims, dst);
      if (options.root_sift) root_sift_128(dst);
    }
    kept += row_kept;
    if (kept > 0 && (kept + per_row > capacity || r + 1 == sift.frames_y())) {
      sink(block.data(), kept);
      kept = 0;
    }
  }
}

}  // namespace

void for_each_dense_sift_block(const cv::Mat& grey, const DenseSiftOptions& options,
                               const std::function<void(int scale, const float* rows, int count)>& sink) {
  const int largest = *std::max_element(options.bin_sizes.begin(), options.bin_sizes.end());
  for (std::size_t scale = 0; scale < options.bin_sizes.size(); ++scale) {
    const int size = options.bin_sizes[scale];
    dense_sift_scale_blocks(grey, size, dense_sift_scale_offset(size, largest), options,
                            [&](const float* rows, int count) { sink(static_cast<int>(scale), rows, count); });
  }
}

cv::Mat dense_sift_one_scale(const cv::Mat& grey, int bin_size, int max_bin_size, const DenseSiftOptions& options) {
  std::vector<cv::Mat> parts;
  dense_sift_scale_blocks(
      grey, bin_size, dense_sift_scale_offset(bin_size, max_bin_size), options, [&](const float* rows, int count) {
        parts.push_back(cv::Mat(count, FlatDenseSift::kDims, CV_32F, const_cast<float*>(rows)).clone());
      });
  cv::Mat out(0, FlatDenseSift::kDims, CV_32F);
  if (!parts.empty()) cv::vconcat(parts, out);
  return out;
}

void for_each_dense_sift_scale(const cv::Mat& grey, const DenseSiftOptions& options,
                               const std::function<void(const cv::Mat& descriptors)>& sink) {
  const int largest = *std::max_element(options.bin_sizes.begin(), options.bin_sizes.end());
  for (const int size : options.bin_sizes) sink(dense_sift_one_scale(grey, size, largest, options));
}

}  // namespace vprbench::densevlad
