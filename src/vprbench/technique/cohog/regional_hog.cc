#include "vprbench/technique/cohog/regional_hog.h"

#include <immintrin.h>

#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/technique/cohog/cell_matcher.h"
#include "vprbench/technique/cohog/gradient_rows.h"

namespace vprbench::cohog {
namespace {

// Exactly fmodf(a, unit) for 0 <= a <= 360 (with Python's sign rule, moot for a >= 0), without the libm
// call: a - q * unit is exact in float64 and the true remainder is representable as a float.
inline float float_mod(float a, int unit) {
  const int q = static_cast<int>(static_cast<double>(a) / unit);
  double r = static_cast<double>(a) - static_cast<double>(q) * unit;
  if (r < 0) r += unit;
  if (r >= unit) r -= unit;
  return static_cast<float>(r);
}

// One pixel's two votes, as the original's typed C computes them: the integer `angle_unit = 360 / bin_size`,
// `cdef float` magnitude, angle and remainder; `(1.0 - mod / unit)` is double, `(mod / unit)` float.
inline void rh_vote(double weighted, double angle, int bins, double& vote_lo, double& vote_hi, int& bin_lo,
                    int& bin_hi) {
  const int unit = 360 / bins;
  const auto unit_f = static_cast<float>(unit);
  const auto strength = static_cast<float>(std::fabs(weighted));
  const auto a = static_cast<float>(angle);
  const int idx = static_cast<int>(a / unit_f);
  const float mod = float_mod(a, unit);
  int lo = idx, hi = (idx + 1) % bins;
  if (idx == bins) {
    lo = idx - 1;
    hi = idx % bins;
  }
  bin_lo = lo;
  bin_hi = hi;
  vote_lo = static_cast<double>(strength) * (1.0 - static_cast<double>(mod / unit_f));
  vote_hi = static_cast<double>(strength * (mod / unit_f));
}

void rh_votes_scalar(const double* weighted, const double* angle, int begin, int end, int bins, double* vote_lo,
                     double* vote_hi, int* bin_lo, int* bin_hi) {
  for (int x = begin; x < end; ++x) rh_vote(weighted[x], angle[x], bins, vote_lo[x], vote_hi[x], bin_lo[x], bin_hi[x]);
}

// rh_vote for 8 pixels at a time, the same IEEE operations lane by lane (divisions, conversions and
// truncations are exactly rounded in both), so the same bits. Returns how many pixels it did: it stops
// before the first group with an angle outside [0, 360] (never from cv::phase; the scalar code then
// takes over with its general modulo).
__attribute__((target("avx512f"))) int rh_votes_avx512(const double* weighted, const double* angle, int n, int bins,
                                                       double* vote_lo, double* vote_hi, int* bin_lo, int* bin_hi) {
  // Masked forms throughout: GCC 12 warns on the plain conversions (their undefined pass-through).
  constexpr __mmask8 kAll = 0xFF;
  const int unit = 360 / bins;
  const __m256 unit_f = _mm256_set1_ps(static_cast<float>(unit));
  const __m512d unit_d = _mm512_set1_pd(unit), zero_d = _mm512_setzero_pd(), one_d = _mm512_set1_pd(1.0);
  const __m256i bins_v = _mm256_set1_epi32(bins), zero_i = _mm256_setzero_si256(), one_i = _mm256_set1_epi32(1);
  int x = 0;
  for (; x + 8 <= n; x += 8) {
    const __m256 strength = _mm512_maskz_cvtpd_ps(kAll, _mm512_abs_pd(_mm512_loadu_pd(weighted + x)));
    const __m256 a = _mm512_maskz_cvtpd_ps(kAll, _mm512_loadu_pd(angle + x));
    const __m256i idx = _mm256_cvttps_epi32(_mm256_div_ps(a, unit_f));
    // float_mod: q = trunc(a / unit) in float64, r = a - q unit, brought into [0, unit).
    const __m512d ad = _mm512_maskz_cvtps_pd(kAll, a);
    const __m512d q = _mm512_maskz_cvtepi32_pd(kAll, _mm512_maskz_cvttpd_epi32(kAll, _mm512_div_pd(ad, unit_d)));
    __m512d r = _mm512_sub_pd(ad, _mm512_mul_pd(q, unit_d));
    r = _mm512_mask_add_pd(r, _mm512_cmp_pd_mask(r, zero_d, _CMP_LT_OQ), r, unit_d);
    r = _mm512_mask_sub_pd(r, _mm512_cmp_pd_mask(r, unit_d, _CMP_GE_OQ), r, unit_d);
    const __m256 frac = _mm256_div_ps(_mm512_maskz_cvtpd_ps(kAll, r), unit_f);  // mod / unit, in float
    // idx in [0, bins] (an angle in [0, 360]): lo = idx, hi = idx + 1 wrapped; idx == bins: lo = bins - 1, hi = 0.
    const __m256i out_of_range = _mm256_or_si256(_mm256_cmpgt_epi32(zero_i, idx), _mm256_cmpgt_epi32(idx, bins_v));
    if (!_mm256_testz_si256(out_of_range, out_of_range)) break;
    const __m256i at_top = _mm256_cmpeq_epi32(idx, bins_v);
    const __m256i lo = _mm256_sub_epi32(idx, _mm256_and_si256(at_top, one_i));
    __m256i hi = _mm256_add_epi32(idx, one_i);
    hi = _mm256_andnot_si256(_mm256_cmpgt_epi32(hi, _mm256_sub_epi32(bins_v, one_i)), hi);  // bins, bins + 1 -> 0
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(bin_lo + x), lo);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(bin_hi + x), hi);
    _mm512_storeu_pd(vote_lo + x, _mm512_mul_pd(_mm512_maskz_cvtps_pd(kAll, strength),
                                                _mm512_sub_pd(one_d, _mm512_maskz_cvtps_pd(kAll, frac))));
    _mm512_storeu_pd(vote_hi + x, _mm512_maskz_cvtps_pd(kAll, _mm256_mul_ps(strength, frac)));
  }
  return x;
}

}  // namespace

namespace {

// The table of img = sqrt(gray / max(gray)) * 255 in float64 (only 256 grey levels: a table gives exactly
// numpy's values); false for a blank image (max 0).
bool gamma_table(const cv::Mat& gray_u8, double (&gamma)[256]) {
  double max_value = 0;
  cv::minMaxLoc(gray_u8, nullptr, &max_value);
  if (max_value == 0) return false;
  for (int v = 0; v < 256; ++v) gamma[v] = std::sqrt(static_cast<double>(v) / max_value) * 255;
  return true;
}

// img itself; false for a blank image.
bool gamma_image(const cv::Mat& gray_u8, cv::Mat& img) {
  double gamma[256];
  if (!gamma_table(gray_u8, gamma)) return false;
  img.create(gray_u8.size(), CV_64F);
  for (int r = 0; r < gray_u8.rows; ++r) {
    const auto* src = gray_u8.ptr<std::uint8_t>(r);
    auto* dst = img.ptr<double>(r);
    for (int c = 0; c < gray_u8.cols; ++c) dst[c] = gamma[src[c]];
  }
  return true;
}

}  // namespace

bool regional_hog_gradients(const cv::Mat& gray_u8, cv::Mat& weighted, cv::Mat& angle) {
  // Per-thread work images: a fresh 2 MB float64 image per step and per image costs page faults (glibc
  // maps large blocks anew each time), more than some of the steps themselves.
  thread_local cv::Mat img, gx, gy;
  if (!gamma_image(gray_u8, img)) return false;
  cv::Sobel(img, gx, CV_64F, 1, 0, 5);
  cv::Sobel(img, gy, CV_64F, 0, 1, 5);
  cv::addWeighted(gx, 0.5, gy, 0.5, 0, weighted);  // the original's "magnitude" (before abs)
  cv::phase(gx, gy, angle, true);
  return true;
}

cv::Mat regional_hog_blocks(const std::vector<double>& cells, int cells_y, int cells_x, int bins, cv::Mat* factors) {
  const int blocks_y = cells_y - 1, blocks_x = cells_x - 1;
  const int depth = 4 * bins;
  cv::Mat out(blocks_y * blocks_x, depth, CV_32F);
  CellFactorsView view;
  if (factors) {
    *factors = make_cell_factors(cells_y, cells_x, bins);
    view = cell_factors_view(*factors);
    for (std::size_t k = 0; k < cells.size(); ++k) view.cells[k] = static_cast<float>(cells[k]);
  }
  for (int i = 0; i < blocks_y; ++i)
    for (int j = 0; j < blocks_x; ++j) {
      double block[256];
      const int corners[4][2] = {{i, j}, {i, j + 1}, {i + 1, j}, {i + 1, j + 1}};
      for (int k = 0; k < 4; ++k) {
        const double* h = &cells[static_cast<std::size_t>((corners[k][0] * cells_x + corners[k][1]) * bins)];
        for (int b = 0; b < bins; ++b) block[k * bins + b] = h[b];
      }
      double sum = 0;  // math.sqrt(sum(i ** 2 ...)), summed in order, stored in a float
      for (int k = 0; k < depth; ++k) sum += block[k] * block[k];
      const auto magnitude = static_cast<float>(std::sqrt(sum));
      if (factors) view.inv_norms[i * blocks_x + j] = magnitude != 0 ? 1.0f / magnitude : 0.0f;
      float* row = out.ptr<float>(i * blocks_x + j);
      for (int k = 0; k < depth; ++k)
        row[k] = static_cast<float>(magnitude != 0 ? block[k] / static_cast<double>(magnitude) : block[k]);
    }
  return out;
}

cv::Mat regional_hog(const cv::Mat& gray_u8, int cell, int bins, cv::Mat* factors) {
  check_regional_hog_input(gray_u8, cell);
  const int cells_y = gray_u8.rows / cell, cells_x = gray_u8.cols / cell;
  const auto blank = [&] {
    if (factors) factors->release();  // a blank image never reaches a matcher's products
    return cv::Mat((cells_y - 1) * (cells_x - 1), 4 * bins, CV_32F,
                   cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  };

  static const bool avx512 = __builtin_cpu_supports("avx512f");
  thread_local std::vector<double> cells;
  cells.assign(static_cast<std::size_t>(cells_y * cells_x * bins), 0.0);
  // Each pixel's two votes first (element-wise, the same operations), then added to the histograms. A bin's
  // sum must keep the original's order (rows of the cell, then pixels left to right), but consecutive pixels
  // of a cell mostly vote the same bins, and one running sum per bin in pixel order made a chain of dependent
  // read-modify-writes. Adding column k of every cell of the row before column k + 1 keeps each bin's order
  // (a cell's columns still come left to right, its rows top to bottom) with the cells' sums independent.
  const int width = cells_x * cell;
  thread_local std::vector<double> vote_lo, vote_hi;
  thread_local std::vector<int> bin_lo, bin_hi;
  vote_lo.resize(static_cast<std::size_t>(width));
  vote_hi.resize(static_cast<std::size_t>(width));
  bin_lo.resize(static_cast<std::size_t>(width));
  bin_hi.resize(static_cast<std::size_t>(width));
  const auto vote_row = [&](int y, const double* wr, const double* ar) {
    const int simd_end =
        avx512 ? rh_votes_avx512(wr, ar, width, bins, vote_lo.data(), vote_hi.data(), bin_lo.data(), bin_hi.data()) : 0;
    rh_votes_scalar(wr, ar, simd_end, width, bins, vote_lo.data(), vote_hi.data(), bin_lo.data(), bin_hi.data());
    double* row_cells = &cells[static_cast<std::size_t>((y / cell) * cells_x * bins)];
    for (int k = 0; k < cell; ++k)
      for (int j = 0; j < cells_x; ++j) {
        const auto x = static_cast<std::size_t>(j * cell + k);
        double* hist = row_cells + j * bins;
        hist[bin_lo[x]] += vote_lo[x];
        hist[bin_hi[x]] += vote_hi[x];
      }
  };
  if (gradient_rows_available() && gray_u8.rows >= 3 && gray_u8.cols >= 3) {
    // The gradients row by row, each voted while it is in cache (gradient_rows.h: the same bits as the calls
    // regional_hog_gradients makes, without its four whole-image float64 arrays).
    double gamma[256];
    if (!gamma_table(gray_u8, gamma)) return blank();
    gradient_rows(gray_u8, gamma, cells_y * cell, vote_row);
  } else {
    thread_local cv::Mat weighted, angle;
    if (!regional_hog_gradients(gray_u8, weighted, angle)) return blank();
    for (int y = 0; y < cells_y * cell; ++y) vote_row(y, weighted.ptr<double>(y), angle.ptr<double>(y));
  }
  return regional_hog_blocks(cells, cells_y, cells_x, bins, factors);
}

void check_regional_hog_input(const cv::Mat& gray_u8, int cell) {
  if (gray_u8.type() != CV_8UC1) throw Error("cohog: regional HOG needs an 8-bit single-channel image");
  if (gray_u8.rows / cell < 2 || gray_u8.cols / cell < 2) throw Error("cohog: image too small for 2x2-cell blocks");
}

}  // namespace vprbench::cohog
