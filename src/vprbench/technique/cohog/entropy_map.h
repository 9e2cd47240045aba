#pragma once
#include <vector>

#include <opencv2/core.hpp>

namespace vprbench::cohog {

// Local entropy with skimage.filters.rank.entropy semantics (scikit-image 0.19): for every pixel of an
// 8-bit image, the histogram of the pixels under a disk footprint (x^2 + y^2 <= r^2, pixels outside the
// image not counted), entropy in bits, each term computed as skimage does (p * log(p) / ln 2, bins in
// ascending order), float64 output. Bit-identical to skimage, which matters because the CoHOG region
// threshold is applied to it.
class RankEntropy {
 public:
  explicit RankEntropy(int radius);
  cv::Mat apply(const cv::Mat& gray_u8) const;  // CV_8UC1 in, CV_64FC1 out
  // The same, one row at a time without SIMD (what apply runs without AVX-512F): the tests' oracle for the
  // eight-rows-at-once path.
  cv::Mat apply_one_row_at_a_time(const cv::Mat& gray_u8) const;
  int radius() const { return radius_; }
  // The disk footprint: its offsets from the centre, and per row offset dy + radius its largest |dx| (what a
  // histogram sliding one column right removes on the left and adds on the right).
  const std::vector<cv::Point>& offsets() const { return offsets_; }
  const std::vector<int>& half_width() const { return half_width_; }

 private:
  void apply_rows_scalar(const cv::Mat& gray_u8, cv::Mat& out) const;
  void apply_rows_avx512(const cv::Mat& gray_u8, cv::Mat& out) const;  // the same bits, eight rows at a time
  int radius_;
  std::vector<cv::Point> offsets_;  // footprint offsets from the centre
  std::vector<int> half_width_;     // per row offset dy + radius: the disk's largest |dx| on that row
  int population_max_;
  std::vector<double> term_;  // term_[count * (population_max_ + 1) + pop] = p log p / ln 2
};

// numpy's np.sum over a 2-D window of a float64 image (pairwise summation over the flattened window, as
// numpy's buffered reduction does), so that a region whose mean entropy sits right at the threshold is decided as the
// original does.
double numpy_window_sum(const cv::Mat& image_f64, int row, int col, int height, int width);

// CoHOG's region goodness: for block (a, b), the entropy summed over the 2 cell x 2 cell window at
// (cell a, cell b), divided by 8 (bits) and by the window's pixel count; 1 when >= threshold, else 0.
// `entropy_full` is the entropy map resized to the HOG image size. Returns 1 x blocks CV_32F.
cv::Mat region_goodness(const cv::Mat& entropy_full, int cell, int blocks_per_side, double threshold);

}  // namespace vprbench::cohog
