// FastHog's AVX-512 kernels (fast_hog_avx512.h): OpenCV's operations in OpenCV's order, 16 lanes at once, so
// that every value is the scalar code's.
#include "vprbench/technique/hog/fast_hog_avx512.h"

#include <immintrin.h>

namespace vprbench::fast_hog {

// Each kernel is compiled for these extensions on its own (the rest of the build is for plain x86-64), so it
// runs only where avx512_supported() says they are there.
#define VPRBENCH_FAST_HOG_AVX512 __attribute__((target("avx512f,avx512bw,avx512vbmi,fma")))

namespace {

// The AVX-512 code below uses the zero-masked forms with every lane on: GCC 12 warns (maybe-uninitialized)
// inside the plain ones.
constexpr __mmask16 kAll = 0xFFFF;
// Products that feed an addition are rounded on their own, as in OpenCV's code: the _round_ forms are never
// contracted into a fused multiply-add.
constexpr int kRound = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;

// 16 bytes from p, widened to int32.
VPRBENCH_FAST_HOG_AVX512 inline __m512i load16(const std::uint8_t* p) {
  return _mm512_maskz_cvtepu8_epi32(kAll, _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}

// The default shape's row in one pass (one cell per block, the block 2 * S pixels, the stride S): each
// pixel's one-hot vote vector is made in a register (as onehot_avx512) and added, weighted, to the 2
// blocks over it; block bx's weight of its pixel j is taps[j] (j = 0 .. 2 S - 1, all there). Pixel group g
// (pixels g S .. g S + S - 1) is the left half of block g and the right half of block g - 1, whose sum is
// written once both halves are in registers. All pixels of the row are the vector code's.
template <int S>
VPRBENCH_FAST_HOG_AVX512 void row_cells_fused(int width, int blocks, int bins, const FastHog::Tap* taps, Scratch& s) {
  const float* __restrict g0s = s.g0.data();
  const float* __restrict g1s = s.g1.data();
  const std::int32_t* __restrict h0s = s.h0.data();
  const std::int32_t* __restrict perm = s.perm.data();
  __mmask16* __restrict masks = s.perm_mask.data();  // not const: _load_mask16 takes a plain pointer
  float* __restrict row_cells = s.row_cells.data();
  __m512 w[2 * S];
#pragma GCC unroll 32
  for (int t = 0; t < 2 * S; ++t) w[t] = _mm512_set1_ps(taps[t].weight);
  __m512 left_of_previous = _mm512_setzero_ps();  // block g - 1's left half
  for (int g = 0; g < width / S; ++g) {
    const int x0 = g * S, base = x0 & ~15;
    const __m512 g0 = _mm512_loadu_ps(g0s + base), g1 = _mm512_loadu_ps(g1s + base);
    __m512 left = _mm512_setzero_ps(), right = _mm512_setzero_ps();
#pragma GCC unroll 16
    for (int q = 0; q < S; ++q) {
      const int x = x0 + q, h = h0s[x];
      const __m512i pick = _mm512_loadu_si512(perm + ((x - base) * bins + h) * 16);
      const __m512 v = _mm512_maskz_permutex2var_ps(_load_mask16(masks + h), g0, pick, g1);
      left = _mm512_fmadd_ps(w[q], v, left);
      right = _mm512_fmadd_ps(w[S + q], v, right);
    }
    if (g >= 1 && g - 1 < blocks) _mm512_storeu_ps(row_cells + (g - 1) * 16, _mm512_add_ps(left_of_previous, right));
    left_of_previous = left;
  }
}

// Cell column cx of every block of the row when its N taps are N consecutive pixels: the weights stay in
// registers and each tap is one fused multiply-add from memory (4 running sums hide its latency).
template <int N>
VPRBENCH_FAST_HOG_AVX512 void cell_column(const float* onehot, int blocks, int cells, int stride, int cx,
                                          const FastHog::Tap* taps, float* row_cells) {
  __m512 w[N];
#pragma GCC unroll 32
  for (int t = 0; t < N; ++t) w[t] = _mm512_set1_ps(taps[t].weight);
  const int first = taps[0].index;
  for (int bx = 0; bx < blocks; ++bx) {
    const float* v = onehot + (static_cast<std::size_t>(bx) * stride + first) * 16;
    __m512 acc[4] = {_mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps()};
#pragma GCC unroll 32
    for (int t = 0; t < N; ++t) acc[t % 4] = _mm512_fmadd_ps(w[t], _mm512_loadu_ps(v + t * 16), acc[t % 4]);
    _mm512_storeu_ps(row_cells + (bx * cells + cx) * 16,
                     _mm512_add_ps(_mm512_add_ps(acc[0], acc[1]), _mm512_add_ps(acc[2], acc[3])));
  }
}

// Any other cell column: the taps from the table.
VPRBENCH_FAST_HOG_AVX512 void cell_column_any(const float* onehot, int blocks, int cells, int stride, int cx,
                                              const FastHog::Tap* taps, int n, float* row_cells) {
  for (int bx = 0; bx < blocks; ++bx) {
    const float* base = onehot + static_cast<std::size_t>(bx) * stride * 16;
    __m512 acc0 = _mm512_setzero_ps(), acc1 = _mm512_setzero_ps();
    int k = 0;
    for (; k + 2 <= n; k += 2) {
      acc0 = _mm512_fmadd_ps(_mm512_set1_ps(taps[k].weight), _mm512_loadu_ps(base + taps[k].index * 16), acc0);
      acc1 = _mm512_fmadd_ps(_mm512_set1_ps(taps[k + 1].weight), _mm512_loadu_ps(base + taps[k + 1].index * 16), acc1);
    }
    if (k < n) acc0 = _mm512_fmadd_ps(_mm512_set1_ps(taps[k].weight), _mm512_loadu_ps(base + taps[k].index * 16), acc0);
    _mm512_storeu_ps(row_cells + (bx * cells + cx) * 16, _mm512_add_ps(acc0, acc1));
  }
}

}  // namespace

bool avx512_supported() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                          __builtin_cpu_supports("avx512vbmi") && __builtin_cpu_supports("fma");
  return yes;
}

void prepare_onehot_avx512(int width, int bins, Scratch& s) {
  s.onehot.resize(static_cast<std::size_t>(width) * 16);
  s.perm.assign(static_cast<std::size_t>(bins) * 16 * 16, 0);
  s.perm_mask.resize(bins);
  for (int h = 0; h < bins; ++h) {
    const int h1 = (h + 1) % bins;
    s.perm_mask[h] = static_cast<__mmask16>((1u << h) | (1u << h1));
    for (int p = 0; p < 16; ++p) {  // pixel p of 16: lane h takes g0[p], lane h1 takes g1[p] (source 2)
      s.perm[(p * bins + h) * 16 + h] = p;
      s.perm[(p * bins + h) * 16 + h1] = 16 + p;
    }
  }
}

VPRBENCH_FAST_HOG_AVX512 void split_row_avx512(const std::uint8_t* row, int width, std::uint8_t* const planar[3]) {
  alignas(64) static const std::uint8_t kSplit[64] = {0, 3, 6, 9,  12, 15, 18, 21, 24, 27, 30, 33, 36, 39, 42, 45,
                                                      1, 4, 7, 10, 13, 16, 19, 22, 25, 28, 31, 34, 37, 40, 43, 46,
                                                      2, 5, 8, 11, 14, 17, 20, 23, 26, 29, 32, 35, 38, 41, 44, 47,
                                                      0, 0, 0, 0,  0,  0,  0,  0,  0,  0,  0,  0,  0,  0,  0,  0};
  const __m512i split = _mm512_load_si512(kSplit);
  const std::size_t bytes = static_cast<std::size_t>(width) * 3;
  for (int x0 = 0; x0 < width; x0 += 16) {
    const std::size_t at = static_cast<std::size_t>(x0) * 3;
    const std::size_t left = bytes - at;
    const __mmask64 take = left >= 64 ? ~__mmask64{0} : (__mmask64{1} << left) - 1;
    const __m512i v = _mm512_maskz_permutexvar_epi8(~__mmask64{0}, split, _mm512_maskz_loadu_epi8(take, row + at));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(planar[0] + 1 + x0), _mm512_maskz_extracti32x4_epi32(0xF, v, 0));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(planar[1] + 1 + x0), _mm512_maskz_extracti32x4_epi32(0xF, v, 1));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(planar[2] + 1 + x0), _mm512_maskz_extracti32x4_epi32(0xF, v, 2));
  }
  for (int c = 0; c < 3; ++c) {
    planar[c][0] = planar[c][2];
    planar[c][width + 1] = planar[c][width - 1];
  }
}

VPRBENCH_FAST_HOG_AVX512 void row_avx512(std::uint8_t* const up[3], std::uint8_t* const mid[3],
                                         std::uint8_t* const down[3], int end, float angle_scale, int bins,
                                         Scratch& s) {
  const __m512i bins_v = _mm512_set1_epi32(bins), zero_i = _mm512_setzero_si512();
  const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.f), half = _mm512_set1_ps(0.5f);
  const __m512 eps = _mm512_set1_ps(kCvAtanEps), p1 = _mm512_set1_ps(kCvAtanP1), p3 = _mm512_set1_ps(kCvAtanP3);
  const __m512 p5 = _mm512_set1_ps(kCvAtanP5), p7 = _mm512_set1_ps(kCvAtanP7), deg90 = _mm512_set1_ps(90.f);
  const __m512 deg180 = _mm512_set1_ps(180.f), deg360 = _mm512_set1_ps(360.f);
  const __m512 to_rad = _mm512_set1_ps(kDegToRad), scale = _mm512_set1_ps(angle_scale);
  float* __restrict g0s = s.g0.data();
  float* __restrict g1s = s.g1.data();
  std::int32_t* __restrict h0s = s.h0.data();
  for (int x0 = 0; x0 < end; x0 += 16) {
    __m512 dx[3], dy[3], m[3];
    for (int c = 0; c < 3; ++c) {
      dx[c] = _mm512_maskz_cvtepi32_ps(kAll, _mm512_sub_epi32(load16(mid[c] + x0 + 2), load16(mid[c] + x0)));
      dy[c] = _mm512_maskz_cvtepi32_ps(kAll, _mm512_sub_epi32(load16(down[c] + x0 + 1), load16(up[c] + x0 + 1)));
      m[c] = _mm512_add_ps(_mm512_mul_ps(dx[c], dx[c]), _mm512_mul_ps(dy[c], dy[c]));  // exact integers
    }
    // OpenCV's SIMD rule: channel 2 over 1 only when larger, then that over 0 only when larger.
    const __mmask16 take2 = _mm512_cmp_ps_mask(m[2], m[1], _CMP_GT_OQ);
    __m512 gx = _mm512_mask_blend_ps(take2, dx[1], dx[2]), gy = _mm512_mask_blend_ps(take2, dy[1], dy[2]);
    const __mmask16 over0 = _mm512_cmp_ps_mask(_mm512_maskz_max_ps(kAll, m[2], m[1]), m[0], _CMP_GT_OQ);
    gx = _mm512_mask_blend_ps(over0, dx[0], gx);
    gy = _mm512_mask_blend_ps(over0, dy[0], gy);
    const __m512 mag = _mm512_maskz_sqrt_ps(kAll, _mm512_add_ps(_mm512_mul_ps(gx, gx), _mm512_mul_ps(gy, gy)));
    // cartToPolar's vector atan. The products that feed a subtraction are rounded on their own (the
    // _round_ forms are never contracted into a fused multiply-add), as in OpenCV's code.
    const __m512 ax = _mm512_abs_ps(gx), ay = _mm512_abs_ps(gy);
    const __m512 c =
        _mm512_div_ps(_mm512_maskz_min_ps(kAll, ax, ay), _mm512_add_ps(_mm512_maskz_max_ps(kAll, ax, ay), eps));
    const __m512 cc = _mm512_mul_ps(c, c);
    const __m512 poly = _mm512_fmadd_ps(_mm512_fmadd_ps(_mm512_fmadd_ps(cc, p7, p5), cc, p3), cc, p1);
    __m512 a = _mm512_maskz_mul_round_ps(kAll, poly, c, kRound);
    a = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(ax, ay, _CMP_GE_OQ), _mm512_sub_ps(deg90, a), a);
    a = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(gx, zero, _CMP_LT_OQ), a, _mm512_sub_ps(deg180, a));
    a = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(gy, zero, _CMP_LT_OQ), a, _mm512_sub_ps(deg360, a));
    const __m512 angle = _mm512_maskz_mul_round_ps(kAll, a, to_rad, kRound);
    __m512 t = _mm512_sub_ps(_mm512_maskz_mul_round_ps(kAll, angle, scale, kRound), half);
    const __m512 fl = _mm512_maskz_roundscale_ps(kAll, t, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    __m512i h = _mm512_maskz_cvttps_epi32(kAll, fl);
    t = _mm512_sub_ps(t, fl);
    _mm512_storeu_ps(g0s + x0, _mm512_mul_ps(mag, _mm512_sub_ps(one, t)));
    _mm512_storeu_ps(g1s + x0, _mm512_mul_ps(mag, t));
    h = _mm512_mask_add_epi32(h, _mm512_cmplt_epi32_mask(h, zero_i), h, bins_v);
    h = _mm512_mask_sub_epi32(h, _mm512_cmpge_epi32_mask(h, bins_v), h, bins_v);
    _mm512_storeu_si512(h0s + x0,
                        h);  // the second bin is h + 1 (mod bins): onehot_avx512's table (prepare_onehot_avx512)
  }
}

VPRBENCH_FAST_HOG_AVX512 void onehot_avx512(int end, int bins, Scratch& s) {
  // Plain pointers: through the thread-local scratch the compiler reloads every one after each store.
  const float* __restrict g0s = s.g0.data();
  const float* __restrict g1s = s.g1.data();
  const std::int32_t* __restrict h0s = s.h0.data();
  const std::int32_t* __restrict perm = s.perm.data();
  __mmask16* __restrict masks = s.perm_mask.data();  // not const: _load_mask16 takes a plain pointer
  float* __restrict onehot = s.onehot.data();
  for (int x0 = 0; x0 < end; x0 += 16) {
    const __m512 g0 = _mm512_loadu_ps(g0s + x0), g1 = _mm512_loadu_ps(g1s + x0);
    float* out = onehot + static_cast<std::size_t>(x0) * 16;
    const std::int32_t* h = h0s + x0;
    if (x0 + 16 <= end) {
#pragma GCC unroll 16
      for (int p = 0; p < 16; ++p) {
        const __m512i pick = _mm512_loadu_si512(perm + (p * bins + h[p]) * 16);
        _mm512_storeu_ps(out + p * 16, _mm512_maskz_permutex2var_ps(_load_mask16(masks + h[p]), g0, pick, g1));
      }
      continue;
    }
    for (int p = 0; p < end - x0; ++p) {
      const __m512i pick = _mm512_loadu_si512(perm + (p * bins + h[p]) * 16);
      _mm512_storeu_ps(out + p * 16, _mm512_maskz_permutex2var_ps(_load_mask16(masks + h[p]), g0, pick, g1));
    }
  }
}

VPRBENCH_FAST_HOG_AVX512 void row_cells_default_shape_avx512(int width, int blocks, int bins, const FastHog::Tap* taps,
                                                             Scratch& s) {
  row_cells_fused<8>(width, blocks, bins, taps, s);
}

VPRBENCH_FAST_HOG_AVX512 void add_row_avx512(const float* row_cells, std::size_t slots, int cells, int cy, float w,
                                             float* rows) {
  const __m512 wv = _mm512_set1_ps(w);
  for (std::size_t slot = 0; slot < slots; ++slot) {
    float* dst = rows + (slot * cells + cy) * 16;
    _mm512_storeu_ps(dst, _mm512_fmadd_ps(wv, _mm512_loadu_ps(row_cells + slot * 16), _mm512_loadu_ps(dst)));
  }
}

void row_cells_avx512(const float* onehot, int blocks, int cells, int stride, const FastHog::Tap* taps,
                      const int* tap_start, float* row_cells) {
  for (int cx = 0; cx < cells; ++cx) {
    const FastHog::Tap* t = taps + tap_start[cx];
    const int n = tap_start[cx + 1] - tap_start[cx];
    const bool consecutive = n > 0 && t[n - 1].index - t[0].index == n - 1;
    if (consecutive && n == 16)
      cell_column<16>(onehot, blocks, cells, stride, cx, t, row_cells);
    else if (consecutive && n == 12)
      cell_column<12>(onehot, blocks, cells, stride, cx, t, row_cells);
    else if (consecutive && n == 24)
      cell_column<24>(onehot, blocks, cells, stride, cx, t, row_cells);
    else if (consecutive && n == 8)
      cell_column<8>(onehot, blocks, cells, stride, cx, t, row_cells);
    else
      cell_column_any(onehot, blocks, cells, stride, cx, t, n, row_cells);
  }
}

// fast_hog.cc's l2hys_batch for 16 blocks in AVX-512 registers: the same operations in the same order per block
// (square roots and divisions are exactly rounded; min_ps(x, clip) is "x < clip ? x : clip" and
// min_ps(clip, x) is std::min(x, clip), NaN included).
VPRBENCH_FAST_HOG_AVX512 void l2hys_batch16_avx512(float* e, int n, std::size_t stride) {
  const __m512 clip = _mm512_set1_ps(kL2HysClip), one = _mm512_set1_ps(1.f);
  const int groups = n / 4 * 4;
  __m512 part[4] = {_mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps()};
  for (int i = 0; i < groups; i += 4)
    for (int k = 0; k < 4; ++k) {
      const __m512 v = _mm512_loadu_ps(e + (i + k) * stride);
      part[k] = _mm512_add_ps(part[k], _mm512_maskz_mul_round_ps(kAll, v, v, kRound));
    }
  __m512 sum = _mm512_add_ps(_mm512_add_ps(part[0], part[1]), _mm512_add_ps(part[2], part[3]));
  for (int i = groups; i < n; ++i) {
    const __m512 v = _mm512_loadu_ps(e + i * stride);
    sum = _mm512_add_ps(sum, _mm512_maskz_mul_round_ps(kAll, v, v, kRound));
  }
  __m512 scale =
      _mm512_div_ps(one, _mm512_add_ps(_mm512_maskz_sqrt_ps(kAll, sum), _mm512_set1_ps(static_cast<float>(n) * 0.1f)));
  for (auto& p : part) p = _mm512_setzero_ps();
  for (int i = 0; i < groups; i += 4)
    for (int k = 0; k < 4; ++k) {
      float* at = e + (i + k) * stride;
      const __m512 v = _mm512_maskz_min_ps(kAll, _mm512_mul_ps(_mm512_loadu_ps(at), scale), clip);
      _mm512_storeu_ps(at, v);
      part[k] = _mm512_add_ps(part[k], _mm512_maskz_mul_round_ps(kAll, v, v, kRound));
    }
  sum = _mm512_add_ps(_mm512_add_ps(part[0], part[1]), _mm512_add_ps(part[2], part[3]));
  for (int i = groups; i < n; ++i) {
    float* at = e + i * stride;
    const __m512 v = _mm512_maskz_min_ps(kAll, clip, _mm512_mul_ps(_mm512_loadu_ps(at), scale));
    _mm512_storeu_ps(at, v);
    sum = _mm512_add_ps(sum, _mm512_maskz_mul_round_ps(kAll, v, v, kRound));
  }
  scale = _mm512_div_ps(one, _mm512_add_ps(_mm512_maskz_sqrt_ps(kAll, sum), _mm512_set1_ps(1e-3f)));
  for (int i = 0; i < n; ++i) _mm512_storeu_ps(e + i * stride, _mm512_mul_ps(_mm512_loadu_ps(e + i * stride), scale));
}

#undef VPRBENCH_FAST_HOG_AVX512

}  // namespace vprbench::fast_hog
