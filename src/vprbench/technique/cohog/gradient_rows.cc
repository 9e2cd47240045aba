#include "vprbench/technique/cohog/gradient_rows.h"

#include <immintrin.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "vprbench/core/error.h"
#include "vprbench/technique/cv_fast_atan.h"

namespace vprbench::cohog {
namespace {

#define VPRBENCH_GR_AVX512 __attribute__((target("avx512f,fma")))

// Sobel's 1-D kernels for ksize 5: the derivative and the smoothing one.
constexpr double kDeriv[5] = {-1, -2, 0, 2, 1};
constexpr double kSmooth[5] = {1, 4, 6, 4, 1};

int reflect101(int i, int n) { return i < 0 ? -i : (i >= n ? 2 * n - 2 - i : i); }

__mmask8 lanes_left(int left) { return left >= 8 ? 0xFF : static_cast<__mmask8>((1u << left) - 1u); }

// One image row through both row filters, as OpenCV's RowFilter<double, double> computes it: s = k0 x[-2], then
// s = fma(k_j, x[j - 2], s) for j = 1..4 (its loop, contracted), on the row padded with reflect-101 pixels.
VPRBENCH_GR_AVX512 void filter_row(const std::uint8_t* row, const double (&table)[256], int width,
                                   std::vector<double>& padded, double* deriv, double* smooth) {
  for (int x = 0; x < width; ++x) padded[static_cast<std::size_t>(x + 2)] = table[row[x]];
  for (const int x : {-2, -1, width, width + 1})
    padded[static_cast<std::size_t>(x + 2)] = padded[static_cast<std::size_t>(reflect101(x, width) + 2)];
  const double* p = padded.data();
  for (int x = 0; x < width; x += 8) {
    const __mmask8 m = lanes_left(width - x);
    __m512d v[5];
    for (int j = 0; j < 5; ++j) v[j] = _mm512_maskz_loadu_pd(m, p + x + j);
    __m512d d = _mm512_mul_pd(_mm512_set1_pd(kDeriv[0]), v[0]);
    __m512d s = _mm512_mul_pd(_mm512_set1_pd(kSmooth[0]), v[0]);
    for (int j = 1; j < 5; ++j) {
      d = _mm512_fmadd_pd(_mm512_set1_pd(kDeriv[j]), v[j], d);
      s = _mm512_fmadd_pd(_mm512_set1_pd(kSmooth[j]), v[j], s);
    }
    _mm512_mask_storeu_pd(deriv + x, m, d);
    _mm512_mask_storeu_pd(smooth + x, m, s);
  }
}

// The column filters of output row y from the row-filtered rows around it (r[k + 2] = row y + k, reflected),
// as OpenCV's SymmColumnFilter<double> computes them (delta 0, contracted): gx from the derivative rows with the
// smoothing kernel, s = fma(6, D0, 0), fma(4, D1 + D-1, s), fma(1, D2 + D-2, s); gy from the smoothed rows with
// the derivative kernel, s = fma(2, S1 - S-1, 0), fma(1, S2 - S-2, s). Then addWeighted(0.5, 0.5, 0) and
// cv::phase in degrees on the values as floats (its vectorised atan: the products that feed a subtraction
// rounded on their own, as OpenCV's code has them).
VPRBENCH_GR_AVX512 void finish_row(const double* const d[5], const double* const s[5], int width, double* weighted,
                                   double* angle) {
  const __m512d zero = _mm512_setzero_pd(), six = _mm512_set1_pd(6), four = _mm512_set1_pd(4), two = _mm512_set1_pd(2),
                one = _mm512_set1_pd(1), half = _mm512_set1_pd(0.5);
  const __m256 eps = _mm256_set1_ps(kCvAtanEps), p1 = _mm256_set1_ps(kCvAtanP1), p3 = _mm256_set1_ps(kCvAtanP3);
  const __m256 p5 = _mm256_set1_ps(kCvAtanP5), p7 = _mm256_set1_ps(kCvAtanP7), deg90 = _mm256_set1_ps(90.f);
  const __m256 deg180 = _mm256_set1_ps(180.f), deg360 = _mm256_set1_ps(360.f), zero_f = _mm256_setzero_ps();
  for (int x = 0; x < width; x += 8) {
    const __mmask8 m = lanes_left(width - x);
    __m512d dv[5], sv[5];  // rows y - 2 .. y + 2
    for (int k = 0; k < 5; ++k) {
      dv[k] = _mm512_maskz_loadu_pd(m, d[k] + x);
      sv[k] = _mm512_maskz_loadu_pd(m, s[k] + x);
    }
    __m512d gx = _mm512_fmadd_pd(six, dv[2], zero);
    gx = _mm512_fmadd_pd(four, _mm512_add_pd(dv[3], dv[1]), gx);
    gx = _mm512_fmadd_pd(one, _mm512_add_pd(dv[4], dv[0]), gx);
    __m512d gy = _mm512_fmadd_pd(two, _mm512_sub_pd(sv[3], sv[1]), zero);
    gy = _mm512_fmadd_pd(one, _mm512_sub_pd(sv[4], sv[0]), gy);
    // 0.5 gx + 0.5 gy: both products are exact, so every order of the sum gives these bits.
    _mm512_mask_storeu_pd(weighted + x, m, _mm512_add_pd(_mm512_mul_pd(gx, half), _mm512_mul_pd(gy, half)));
    const __m256 fx = _mm512_maskz_cvtpd_ps(0xFF, gx), fy = _mm512_maskz_cvtpd_ps(0xFF, gy);
    const __m256 ax = _mm256_andnot_ps(_mm256_set1_ps(-0.f), fx), ay = _mm256_andnot_ps(_mm256_set1_ps(-0.f), fy);
    const __m256 c = _mm256_div_ps(_mm256_min_ps(ax, ay), _mm256_add_ps(_mm256_max_ps(ax, ay), eps));
    const __m256 cc = _mm256_mul_ps(c, c);
    const __m256 poly = _mm256_fmadd_ps(_mm256_fmadd_ps(_mm256_fmadd_ps(cc, p7, p5), cc, p3), cc, p1);
    // Rounded on its own, as OpenCV's code rounds it: this file is compiled with -ffp-contract=off, so the
    // compiler does not fuse it with the subtraction below (CMakeLists.txt).
    __m256 a = _mm256_mul_ps(poly, c);
    a = _mm256_blendv_ps(_mm256_sub_ps(deg90, a), a, _mm256_cmp_ps(ax, ay, _CMP_GE_OQ));
    a = _mm256_blendv_ps(a, _mm256_sub_ps(deg180, a), _mm256_cmp_ps(fx, zero_f, _CMP_LT_OQ));
    a = _mm256_blendv_ps(a, _mm256_sub_ps(deg360, a), _mm256_cmp_ps(fy, zero_f, _CMP_LT_OQ));
    _mm512_mask_storeu_pd(angle + x, m, _mm512_maskz_cvtps_pd(0xFF, a));
  }
}

}  // namespace

bool gradient_rows_available() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma");
  return yes;
}

void gradient_rows(const cv::Mat& gray_u8, const double (&table)[256], int rows,
                   const std::function<void(int y, const double* weighted, const double* angle)>& per_row) {
  if (gray_u8.type() != CV_8UC1 || gray_u8.rows < 3 || gray_u8.cols < 3)
    throw Error("cohog: gradient rows need an 8-bit grey image of at least 3 x 3");
  if (!gradient_rows_available()) throw Error("cohog: gradient rows need AVX-512F");
  const int height = gray_u8.rows, width = gray_u8.cols;
  // Five row-filtered rows at a time, slot = source row mod 5: output row y reads rows y - 2 .. y + 2, and the
  // reflected ones at the borders fall inside that window too.
  const auto stride = static_cast<std::size_t>(width);
  std::vector<double> deriv(5 * stride), smooth(5 * stride), padded(stride + 4), weighted(stride), angle(stride);
  int filtered = 0;  // source rows [0, filtered) are in their slots
  for (int y = 0; y < std::min(rows, height); ++y) {
    for (; filtered < std::min(height, y + 3); ++filtered) {
      const auto slot = static_cast<std::size_t>(filtered % 5) * stride;
      filter_row(gray_u8.ptr<std::uint8_t>(filtered), table, width, padded, deriv.data() + slot, smooth.data() + slot);
    }
    const double* d[5];
    const double* s[5];
    for (int k = -2; k <= 2; ++k) {
      const auto slot = static_cast<std::size_t>(reflect101(y + k, height) % 5) * stride;
      d[k + 2] = deriv.data() + slot;
      s[k + 2] = smooth.data() + slot;
    }
    finish_row(d, s, width, weighted.data(), angle.data());
    per_row(y, weighted.data(), angle.data());
  }
}

}  // namespace vprbench::cohog
