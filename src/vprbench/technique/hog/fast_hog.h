#pragma once
#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

namespace vprbench {

// The descriptor of OpenCV 4.6's cv::HOGDescriptor(win=size, block, stride, cell, bins)::compute over one
// size x size 8-bit BGR image (one window, no padding; aperture 1, winSigma -1, L2Hys 0.2, no gamma
// correction, unsigned gradients: the constructor HogTechnique uses), computed another way, for speed.
//
// What is OpenCV's, reproduced bit for bit: the central differences with reflect-101 borders, the channel of
// largest squared magnitude (with OpenCV's two tie rules: its 4-pixel SIMD loop keeps the lowest channel, its
// scalar tail the highest), cartToPolar's polynomial atan (with the fused multiply-adds of its AVX2 dispatch,
// vector and scalar), the bin split and the L2Hys normalisation with its summation order and epsilons.
// What is done another way: a block's histogram is a sum of per-pixel votes weighted by the Gaussian window
// times the trilinear cell weights, and that weight is a product of an x factor and a y factor; it is summed
// per image row first (each row's partial sums are shared by every block over the row) and then down the
// block's rows. The sums differ from OpenCV's (one running sum per bin over the block's pixels) only by float
// rounding.
class FastHog {
 public:
  enum class Path { kBest, kScalar };  // kScalar: the portable code even where AVX-512 is there (for tests)

  FastHog(int size, int block, int stride, int cell, int bins);
  // False where OpenCV's own code is left to do it: a block histogram of fewer than 4 values (OpenCV's SSE
  // normalisation loop then runs past it: cv::HOGDescriptor::compute crashes, so there is no result to
  // match) or more than 255 bins (OpenCV keeps a bin index in a byte).
  bool supported() const { return supported_; }
  // Whether compute (Path::kBest) runs the AVX-512 code on this machine (AVX-512 F/BW/VBMI, 2 to 16 bins).
  // The portable code is about twice as slow as OpenCV's own: callers fall back to cv::HOGDescriptor without it.
  bool vectorised() const;
  std::size_t dims() const;
  // `bgr`: CV_8UC3, size x size; a view into a larger image counts as a whole image (reflected at its own
  // border, where OpenCV would read the pixels around it). `out`: dims() floats, in OpenCV's order (blocks column by
  // column, the cells of a block column by column, then the bins).
  void compute(const cv::Mat& bgr, float* out, Path path = Path::kBest) const;

  // One tap of a separable weight: a pixel offset (x) or a cell index (y), and its weight.
  struct Tap {
    int index;
    float weight;
  };

 private:
  int size_, block_, stride_, cell_, bins_;
  int blocks_;  // blocks per side
  int cells_;   // cells per block side
  int lanes_;   // floats per (cell, cell) histogram in the work buffers: 16 when bins <= 16, else bins
  float angle_scale_;
  bool supported_;
  // x_taps_[x_tap_start_[c] .. x_tap_start_[c + 1]): the pixels j of a block row that vote in cell column c,
  // with the Gaussian x factor times the cell's tent weight.
  std::vector<Tap> x_taps_;
  std::vector<int> x_tap_start_;
  // y_taps_[y_tap_start_[i] .. y_tap_start_[i + 1]): the cell rows that block row i votes in, likewise.
  std::vector<Tap> y_taps_;
  std::vector<int> y_tap_start_;
};

}  // namespace vprbench
