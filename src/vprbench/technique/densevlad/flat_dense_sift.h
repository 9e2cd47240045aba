#pragma once
#include <vector>

namespace vprbench::densevlad {

// vlfeat's flat-window dense SIFT (vl_dsift with vl_dsift_set_flat_window, the "fast" mode of vl_phow that
// DenseVLAD's authors used), reimplemented so that one scale costs a few passes over the image instead of
// vl_dsift's per-orientation transposed convolutions. Same frames in the same order (row-major, x fastest,
// starting at `offset` on both axes), same 128 values in vl_dsift's C layout (orientation fastest, then
// spatial x, then y), same normalisation (L2, clamp at 0.2, L2, each L2 with vlfeat's +FLT_EPSILON) and the
// same `norm` (the descriptor's mass before normalisation over the frame area) that the contrast threshold
// reads. Equal to vl_dsift to 2e-6 on textured images and 2e-5 on every frame above the contrast threshold
// of real ones; below it vl_dsift's own float rounding (running sums over whole columns) dominates
// (docs/densevlad.md, "Exact to what"; flat_dense_sift_test.cc compares with vl_dsift directly).
//
// The algorithm (vlfeat's documentation of dsift and vl_imconvcoltri):
//  1. gradients by central differences (one-sided at the border), angle by vlfeat's fast atan2
//     approximation, magnitude split linearly between the two nearest of 8 orientation bins;
//  2. each orientation plane filtered by a triangular kernel (bin_size - |t|) / bin_size along y, then x,
//     with the border replicated ("padding by continuity"): the bilinear spatial binning of SIFT;
//  3. the descriptor of a frame gathers the 4 x 4 bin centres (bin_size apart) of the filtered planes, each
//     spatial bin weighted by the mean of the Gaussian window (window_size bins) over its support.
// Here the planes are interleaved (8 orientations of a pixel contiguous), so one spatial bin of a
// descriptor is one contiguous 8-float copy, and only the image rows a frame samples are filtered.
class FlatDenseSift {
 public:
  static constexpr int kDims = 128;

  // `image`: width x height floats, row-major, already smoothed for this scale. Frames cover
  // [offset, width - 1] x [offset, height - 1], as vl_dsift_set_bounds(offset, offset, width - 1, height - 1).
  // The buffers stay allocated for the next call: fresh multi-megabyte buffers per scale cost more in page
  // faults than the filtering itself, so keep one object per thread and call compute() for every scale.
  void compute(const float* image, int width, int height, int bin_size, int step, int offset, double window_size);

  int frames_x() const { return frames_x_; }
  int frames_y() const { return frames_y_; }
  int frames() const { return frames_x_ * frames_y_; }

  // The frames_x() descriptors of frame row `row` (0-based): out gets frames_x() x 128 floats, norms
  // frames_x() values (vl_dsift's VlDsiftKeypoint::norm).
  void row(int row, float* out, float* norms) const;

 private:
  int width_ = 0, height_ = 0, bin_size_ = 1, step_ = 1, offset_ = 0;
  int frames_x_ = 0, frames_y_ = 0;
  float bin_weight_[4][4];       // Gaussian window mean of each spatial bin (y, x)
  std::vector<int> row_slot_;    // image row -> its filtered row in filtered_, or -1 when no frame samples it
  std::vector<float> filtered_;  // [slot][x][8 orientations], filtered along y and x
  // Work space: the last 2 bin_size - 1 rows of orientation planes (a ring), one row filtered along y,
  // that row with its replicated border, one row of x gradients.
  std::vector<float> ring_, vertical_, padded_, gx_;
  std::vector<int> ring_row_;  // which image row each ring slot holds (-1: none)
};

// RootSIFT of one 128-value descriptor in place (Arandjelovic & Zisserman 2012): L1-normalise, then
// square roots, so that the dot product of two descriptors is their Hellinger kernel. A zero row stays zero.
void root_sift_128(float* descriptor);

}  // namespace vprbench::densevlad
