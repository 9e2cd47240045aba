#pragma once
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "vprbench/technique/cohog/entropy_map.h"

namespace vprbench::cohog {

// CoHOG's region goodness (region_goodness in entropy_map.h) decided fast, with the exact path as the judge
// whenever the fast one cannot be sure.
//
// A block's goodness is one comparison, (window sum of the resized entropy map) / denominator >= ET, and its bits
// matter only through that comparison. The exact path computes the rank entropy term by term in skimage's order,
// resizes it to the HOG image (bilinear, float64) and sums each 2 x 2-cell window as numpy does: about a third of
// the encoding. Here:
// - the entropy comes from a sliding histogram that keeps sum(c log2 c) over its counts as a fixed-point
//   integer (updated exactly as counts change), H = log2(N) - sum / N: within 1e-12 of the exact path's value;
// - the resize is linear, resized = V E H^T, with V and H read off cv::resize itself (of identity matrices), so
//   a window's sum is u_a^T E v_b with u_a, v_b the sums of V's and H's rows over the window: 31 x 31 small dot
//   products instead of a 512 x 512 image and a million additions.
// The two values differ by rounding only, far below kMargin (bounds in region_goodness_screen.cc). A window
// within kMargin of the threshold is undecided, and then the whole image's goodness comes from the exact path,
// so the result is always region_goodness's, bit for bit.
class RegionGoodnessScreen {
 public:
  // The CoHOG parameters that shape the goodness: entropy on an entropy_size square image, disk radius, HOG
  // image side `size`, `cell`, blocks_per_side x blocks_per_side blocks, threshold ET.
  RegionGoodnessScreen(int size, int cell, int blocks_per_side, int entropy_size, int entropy_radius, double threshold);

  // The 1 x blocks CV_32F goodness of the entropy_size square 8-bit image `small`, equal to
  // region_goodness(resize(exact_entropy.apply(small)), ...). *used_exact_path (when given) says whether a window
  // was undecided and the exact path ran.
  cv::Mat goodness(const cv::Mat& small_u8, bool* used_exact_path = nullptr) const;

  // The fast entropy map alone (float64, entropy_size square): the tests compare it with RankEntropy's.
  cv::Mat fast_entropy(const cv::Mat& small_u8) const;

  // |fast local value - exact local value| is below 1e-12 (see the .cc); a window is decided only beyond this.
  static constexpr double kMargin = 1e-9;

 private:
  cv::Mat exact_goodness(const cv::Mat& small_u8) const;
  int size_, cell_, blocks_, entropy_size_;
  double threshold_, denominator_;
  RankEntropy exact_entropy_;        // the exact path, and the disk footprint the fast entropy slides too
  std::vector<std::int64_t> raise_;  // raise_[c] = F(c + 1) - F(c), F(c) = c log2 c in fixed point
  std::vector<std::int64_t> fixed_c_log2_c_table_;  // F(c), c = 0 .. disk size
  std::vector<double> log2_population_;             // log2(N) for N = 0 .. disk size
  cv::Mat windows_;  // blocks x entropy_size: u_a (= v_a), the map's rows summed over window a
};

}  // namespace vprbench::cohog
