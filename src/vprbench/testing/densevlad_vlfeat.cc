#include "vprbench/testing/densevlad_vlfeat.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "vprbench/core/error.h"
#include "vprbench/technique/densevlad/vlad.h"

namespace vprbench::testing {

VlDsiftFlat::VlDsiftFlat(const cv::Mat& smoothed, int bin_size, int step, int offset, double window_size) {
  CV_Assert(smoothed.type() == CV_32F && smoothed.isContinuous());
  filter_ = vl_dsift_new(smoothed.cols, smoothed.rows);
  if (!filter_) throw Error("densevlad: out of memory creating the dense SIFT filter");
  VlDsiftDescriptorGeometry geometry;
  geometry.numBinT = 8;
  geometry.numBinX = 4;
  geometry.numBinY = 4;
  geometry.binSizeX = bin_size;
  geometry.binSizeY = bin_size;
  vl_dsift_set_geometry(filter_, &geometry);
  vl_dsift_set_steps(filter_, step, step);
  vl_dsift_set_bounds(filter_, offset, offset, smoothed.cols - 1, smoothed.rows - 1);
  vl_dsift_set_flat_window(filter_, true);
  vl_dsift_set_window_size(filter_, window_size);
  vl_dsift_process(filter_, smoothed.ptr<float>());
}

VlDsiftFlat::~VlDsiftFlat() { vl_dsift_delete(filter_); }

namespace {

// RootSIFT: L1-normalise, then take square roots. SIFT values are non-negative, so no sign is needed.
void vlfeat_root_sift_in_place(float* descriptor, int size) {
  double l1 = 0;
  for (int i = 0; i < size; ++i) l1 += descriptor[i];
  if (l1 <= 0) return;
  for (int i = 0; i < size; ++i) descriptor[i] = static_cast<float>(std::sqrt(descriptor[i] / l1));
}

}  // namespace

cv::Mat dense_sift_one_scale_vlfeat(const cv::Mat& grey, int bin_size, int max_bin_size,
                                    const densevlad::DenseSiftOptions& options) {
  const cv::Mat smoothed = densevlad::smooth_for_scale(grey, bin_size, options);
  const VlDsiftFlat sift(smoothed, bin_size, options.step, densevlad::dense_sift_scale_offset(bin_size, max_bin_size),
                         options.window_size);
  const int count = sift.frames(), size = sift.descriptor_size();
  const float* descriptors = sift.descriptors();
  cv::Mat out(count, size, CV_32F);
  int kept = 0;
  for (int i = 0; i < count; ++i) {
    // Dropped below the contrast threshold, as the library drops them (vl_phow would zero them).
    if (sift.keypoint(i).norm < options.contrast_threshold) continue;
    float* row = out.ptr<float>(kept++);
    std::copy(descriptors + static_cast<std::size_t>(i) * size, descriptors + static_cast<std::size_t>(i + 1) * size,
              row);
    if (options.root_sift) vlfeat_root_sift_in_place(row, size);
  }
  return out.rowRange(0, kept).clone();
}

cv::Mat image_vlad_vlfeat(const cv::Mat& bgr, const densevlad::DenseVladModel& model,
                          const densevlad::DenseSiftOptions& sift) {
  const cv::Mat grey = densevlad::prepare_grey_image(bgr, sift);
  densevlad::VladAccumulator accumulator(model.centroids);
  const int largest = *std::max_element(sift.bin_sizes.begin(), sift.bin_sizes.end());
  for (const int size : sift.bin_sizes) {
    const cv::Mat descriptors = dense_sift_one_scale_vlfeat(grey, size, largest, sift);
    if (descriptors.rows == 0) continue;
    const std::vector<int> nearest = densevlad::assign_to_nearest(descriptors, model.centroids);
    accumulator.add_assigned(descriptors.ptr<float>(), descriptors.rows, nearest.data());
  }
  return densevlad::normalized_vlad(accumulator, model.words());
}

}  // namespace vprbench::testing
