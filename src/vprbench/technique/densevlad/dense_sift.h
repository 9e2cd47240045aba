#pragma once
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vprbench::densevlad {

// How DenseVLAD samples its local descriptors (Torii et al., CVPR 2015, "24/7 place recognition by view
// synthesis", Sec. 4): RootSIFT on a regular grid, several SIFT bin sizes, on a fixed-size grey image.
// The grid follows vlfeat's vl_phow: every scale is smoothed with sigma = sqrt((size / magnif)^2 - 0.25)
// and the grids are offset so that descriptors of all scales share their centres.
struct DenseSiftOptions {
  std::vector<int> bin_sizes = {4, 6, 8, 10};  // SIFT spatial bin width in px; a descriptor spans 4 bins
  int step = 2;                                // grid step in px, the same at every scale
  int image_width = 640;                       // the image is resized to this (aspect ignored) first
  int image_height = 480;
  double magnif = 6.0;                // vl_phow's smoothing factor (bin size / magnif)
  double window_size = 1.5;           // vl_phow's Gaussian window, in bins
  float contrast_threshold = 0.005f;  // descriptors whose pre-normalisation norm is lower are dropped
  bool root_sift = true;              // L1-normalise then square-root (Arandjelovic & Zisserman 2012)

  // Throws vprbench::Error ("<context>: ...") when a value is out of range.
  void check(const std::string& context) const;
};

// "4/6/8/10" <-> {4, 6, 8, 10}; the '/' separator keeps the list inside one spec value.
std::vector<int> parse_bin_sizes(const std::string& text, const std::string& context);
std::string format_bin_sizes(const std::vector<int>& sizes);

// An 8-bit BGR (or grey) image as the float grey image [0, 1] of options' size that the SIFT grid runs on.
cv::Mat prepare_grey_image(const cv::Mat& image, const DenseSiftOptions& options);

// The 0-based offset of a scale's first frame centre in x and y (vl_phow's): floor(1.5 (max_bin_size -
// bin_size)), so that the frame centres of every scale coincide with those of the largest one.
int dense_sift_scale_offset(int bin_size, int max_bin_size);

// The prepared image smoothed for one SIFT bin size (vl_phow: sigma = sqrt((size / magnif)^2 - 0.25)).
cv::Mat smooth_for_scale(const cv::Mat& grey, int bin_size, const DenseSiftOptions& options);

// Extracts the descriptors of one scale of a prepared image: an N x 128 CV_32F matrix (N may be 0), with
// our flat-window dense SIFT (flat_dense_sift.h), low-contrast frames dropped and RootSIFT applied.
cv::Mat dense_sift_one_scale(const cv::Mat& grey, int bin_size, int max_bin_size, const DenseSiftOptions& options);

// Streams every scale's descriptors (as dense_sift_one_scale) in blocks of a few frame rows, `count` x 128
// floats at `rows`, valid during the call: what VLAD needs, without holding a scale's 70k descriptors.
void for_each_dense_sift_block(const cv::Mat& grey, const DenseSiftOptions& options,
                               const std::function<void(int scale, const float* rows, int count)>& sink);

// Calls `sink` once per scale with that scale's descriptors, so callers never hold all scales at once
// (about 280k x 128 floats for a 640 x 480 image at step 2).
void for_each_dense_sift_scale(const cv::Mat& grey, const DenseSiftOptions& options,
                               const std::function<void(const cv::Mat& descriptors)>& sink);

}  // namespace vprbench::densevlad
