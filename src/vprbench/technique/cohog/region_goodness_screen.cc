#include "vprbench/technique/cohog/region_goodness_screen.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace vprbench::cohog {
namespace {

// F(c) = c log2 c in units of 2^-kFractionBits, rounded: at most 0.5 unit off. A histogram of N pixels has at
// most N levels, so sum F is within N / 2 units of the true sum(c log2 c), and H = log2 N - sum / N within
// 2^-(kFractionBits + 1) = 4.5e-13 bits. The exact path (RankEntropy: terms subtracted one by one in float64)
// is within 81 eps H < 6e-14 of the true entropy, so the two maps differ by less than 5.2e-13 per pixel. A
// resized value is a convex combination of the map's (non-negative coefficients summing to 1), so a window's
// sums differ by less than 1024 x 5.2e-13 = 5.3e-10, 6.5e-14 after the division by 8192; the resize's and the
// sums' own rounding (non-negative terms, about 25 eps relative on either side) adds less than 1e-14. kMargin
// (1e-9) leaves four orders of magnitude to spare. For larger disks (up to radius 50, N <= 7845) the exact
// path's error grows to N eps H < 1.2e-11 per pixel, still 1.5e-12 on a local value (which divides by 8 bits
// times the window's pixels). Sums stay int64: at most N log2 N 2^40 < 2^57.
constexpr int kFractionBits = 40;

std::int64_t fixed_c_log2_c(int c) {
  if (c <= 1) return 0;
  return std::llround(static_cast<double>(c) * std::log2(static_cast<double>(c)) * std::ldexp(1.0, kFractionBits));
}

// Rows of the linear map cv::resize applies along one axis, from `from` samples to `to`: resizing the identity
// gives them exactly (each output is its coefficients times 1 and 0).
cv::Mat resize_rows(int from, int to) {
  cv::Mat identity = cv::Mat::eye(from, from, CV_64F), out;
  cv::resize(identity, out, cv::Size(from, to), 0, 0, cv::INTER_LINEAR);  // to x from: output row y's weights
  return out;
}

// window[a] = the sum of the map's rows over window a (rows a cell .. a cell + 2 cell, cut at the image edge, as
// numpy's slicing cuts it).
cv::Mat window_sums(const cv::Mat& rows, int cell, int blocks) {
  cv::Mat out(blocks, rows.cols, CV_64F, cv::Scalar(0));
  for (int a = 0; a < blocks; ++a) {
    const int end = std::min(rows.rows, a * cell + 2 * cell);
    for (int y = a * cell; y < end; ++y) out.row(a) += rows.row(y);
  }
  return out;
}

// The non-zero span of each row of `m`: the few source rows a window reads.
void nonzero_span(const cv::Mat& m, int row, int& begin, int& end) {
  const double* p = m.ptr<double>(row);
  begin = 0;
  end = m.cols;
  while (begin < end && p[begin] == 0) ++begin;
  while (end > begin && p[end - 1] == 0) --end;
}

}  // namespace

RegionGoodnessScreen::RegionGoodnessScreen(int size, int cell, int blocks_per_side, int entropy_size,
                                           int entropy_radius, double threshold)
    : size_(size),
      cell_(cell),
      blocks_(blocks_per_side),
      entropy_size_(entropy_size),
      threshold_(threshold),
      denominator_(8.0 * (cell * 4 * cell)),  // as region_goodness: 8 bits x the full window's pixels
      exact_entropy_(entropy_radius) {
  const int population = static_cast<int>(exact_entropy_.offsets().size());
  for (int c = 0; c < population; ++c) raise_.push_back(fixed_c_log2_c(c + 1) - fixed_c_log2_c(c));
  for (int c = 0; c <= population; ++c) fixed_c_log2_c_table_.push_back(fixed_c_log2_c(c));
  log2_population_.resize(static_cast<std::size_t>(population) + 1, 0.0);
  for (int n = 1; n <= population; ++n) log2_population_[static_cast<std::size_t>(n)] = std::log2(n);
  // resized = V E H^T: V = resize_rows(es, size) along y, H along x, the same map (both images are square).
  const cv::Mat map = resize_rows(entropy_size, size);
  windows_ = window_sums(map, cell, blocks_per_side);
}

cv::Mat RegionGoodnessScreen::fast_entropy(const cv::Mat& small_u8) const {
  const int rows = small_u8.rows, cols = small_u8.cols, r = exact_entropy_.radius();
  cv::Mat out(rows, cols, CV_64F);
  const double unit = std::ldexp(1.0, -kFractionBits);
  // The image inside a border of r pixels of level kOutside, counted like any level: the sliding loop then has
  // no bounds to test, and the outside pixels are taken back out of the sum and the population at the end
  // (their level's F(count) and its count), exactly, since every sum is an integer.
  constexpr int kOutside = 256;
  const int padded_cols = cols + 2 * r;
  std::vector<std::uint16_t> padded(static_cast<std::size_t>((rows + 2 * r) * padded_cols), kOutside);
  for (int y = 0; y < rows; ++y)
    std::copy(small_u8.ptr<std::uint8_t>(y), small_u8.ptr<std::uint8_t>(y) + cols,
              padded.begin() + static_cast<std::ptrdiff_t>((y + r) * padded_cols + r));
  const std::vector<cv::Point>& offsets = exact_entropy_.offsets();
  const std::vector<int>& half_width = exact_entropy_.half_width();
  const int footprint = static_cast<int>(offsets.size());
  int counts[kOutside + 1];
  for (int y = 0; y < rows; ++y) {
    std::fill(std::begin(counts), std::end(counts), 0);
    std::int64_t sum = 0;  // sum over levels (kOutside included) of F(count)
    const std::uint16_t* centre = padded.data() + static_cast<std::ptrdiff_t>((y + r) * padded_cols + r);
    for (const auto& o : offsets) sum += raise_[static_cast<std::size_t>(counts[centre[o.y * padded_cols + o.x]]++)];
    double* row = out.ptr<double>(y);
    for (int x = 0; x < cols; ++x) {
      if (x > 0)
        for (int dy = -r; dy <= r; ++dy) {
          const int w = half_width[static_cast<std::size_t>(dy + r)];
          const std::uint16_t* line = centre + dy * padded_cols + x;
          sum -= raise_[static_cast<std::size_t>(--counts[line[-1 - w]])];
          sum += raise_[static_cast<std::size_t>(counts[line[w]]++)];
        }
      const int outside = counts[kOutside], pop = footprint - outside;
      const std::int64_t inside_sum = sum - fixed_c_log2_c_table_[static_cast<std::size_t>(outside)];
      row[x] = log2_population_[static_cast<std::size_t>(pop)] - static_cast<double>(inside_sum) * unit / pop;
    }
  }
  return out;
}

cv::Mat RegionGoodnessScreen::exact_goodness(const cv::Mat& small_u8) const {
  cv::Mat entropy_full;
  cv::resize(exact_entropy_.apply(small_u8), entropy_full, cv::Size(size_, size_), 0, 0, cv::INTER_LINEAR);
  return region_goodness(entropy_full, cell_, blocks_, threshold_);
}

cv::Mat RegionGoodnessScreen::goodness(const cv::Mat& small_u8, bool* used_exact_path) const {
  if (used_exact_path) *used_exact_path = false;
  const cv::Mat entropy = fast_entropy(small_u8);
  // P = U E (blocks x es), then window (a, b) = P[a] . v_b, each over the few non-zero columns.
  cv::Mat partial(blocks_, entropy_size_, CV_64F, cv::Scalar(0));
  for (int a = 0; a < blocks_; ++a) {
    int begin = 0, end = 0;
    nonzero_span(windows_, a, begin, end);
    double* p = partial.ptr<double>(a);
    for (int k = begin; k < end; ++k) {
      const double u = windows_.at<double>(a, k);
      const double* e = entropy.ptr<double>(k);
      for (int l = 0; l < entropy_size_; ++l) p[l] += u * e[l];
    }
  }
  cv::Mat out(1, blocks_ * blocks_, CV_32F);
  for (int b = 0; b < blocks_; ++b) {
    int begin = 0, end = 0;
    nonzero_span(windows_, b, begin, end);
    const double* v = windows_.ptr<double>(b);
    for (int a = 0; a < blocks_; ++a) {
      const double* p = partial.ptr<double>(a);
      double sum = 0;
      for (int l = begin; l < end; ++l) sum += p[l] * v[l];
      const double margin = sum / denominator_ - threshold_;
      if (std::fabs(margin) <= kMargin) {  // too close to call: the exact path decides every block
        if (used_exact_path) *used_exact_path = true;
        return exact_goodness(small_u8);
      }
      out.at<float>(0, a * blocks_ + b) = margin > 0 ? 1.0f : 0.0f;
    }
  }
  return out;
}

}  // namespace vprbench::cohog
