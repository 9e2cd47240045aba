#pragma once
// DenseVLAD's descriptors and VLAD through vlfeat's own vl_dsift (flat window) and whole-scale descriptor
// matrices assigned by sgemm + scan: an independent implementation of what technique/densevlad/ computes,
// the reference of the DenseVLAD tests and of bench/densevlad_bench.cc (about 10x slower than the library's).
#include <opencv2/core.hpp>

extern "C" {
#include <vl/dsift.h>
}

#include "vprbench/technique/densevlad/dense_sift.h"
#include "vprbench/technique/densevlad/vocabulary_file.h"

namespace vprbench::testing {

// vl_dsift in flat-window mode (4 x 4 spatial bins of `bin_size` px, 8 orientations) run on a smoothed CV_32F
// image, frames every `step` px from (offset, offset): what technique/densevlad/flat_dense_sift.h reimplements.
class VlDsiftFlat {
 public:
  VlDsiftFlat(const cv::Mat& smoothed, int bin_size, int step, int offset, double window_size);
  ~VlDsiftFlat();
  VlDsiftFlat(const VlDsiftFlat&) = delete;
  VlDsiftFlat& operator=(const VlDsiftFlat&) = delete;

  int frames() const { return vl_dsift_get_keypoint_num(filter_); }
  int descriptor_size() const { return vl_dsift_get_descriptor_size(filter_); }
  const float* descriptors() const { return vl_dsift_get_descriptors(filter_); }  // frames() x descriptor_size()
  const VlDsiftKeypoint& keypoint(int i) const { return vl_dsift_get_keypoints(filter_)[i]; }  // x, y, norm

 private:
  VlDsiftFilter* filter_ = nullptr;
};

// As densevlad::dense_sift_one_scale: one scale's descriptors (N x 128 CV_32F), low-contrast frames dropped,
// RootSIFT applied, but computed by vl_dsift.
cv::Mat dense_sift_one_scale_vlfeat(const cv::Mat& grey, int bin_size, int max_bin_size,
                                    const densevlad::DenseSiftOptions& options);

// As densevlad::image_vlad, from dense_sift_one_scale_vlfeat's descriptors, each scale assigned to its words
// by densevlad::assign_to_nearest (sgemm + scan) whatever the CPU.
cv::Mat image_vlad_vlfeat(const cv::Mat& bgr, const densevlad::DenseVladModel& model,
                          const densevlad::DenseSiftOptions& sift);

}  // namespace vprbench::testing
