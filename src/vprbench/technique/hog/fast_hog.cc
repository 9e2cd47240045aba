#include "vprbench/technique/hog/fast_hog.h"

#include <immintrin.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "vprbench/core/error.h"
#include "vprbench/technique/cv_fast_atan.h"

namespace vprbench {
namespace {

// cartToPolar's atan polynomial: technique/cv_fast_atan.h.
constexpr float kFhDegToRad = static_cast<float>(kCvPi / 180);
// cartToPolar works in chunks of this many values and runs its vector loop (AVX2 dispatch: two 8-lane
// vectors a step) on a chunk of at least kFhVectorAtanMin values, its scalar code on shorter ones. Both are
// compiled with FMA, and fused differently: checked against cv::cartToPolar on random integer gradients.
constexpr int kFhAtanChunk = 1024;
constexpr int kFhVectorAtanMin = 16;
constexpr float kFhL2HysClip = 0.2f;

// The per-thread work buffers: reused, since fresh large buffers per image cost page faults on this VM.
struct FhScratch {
  std::vector<float> g0, g1;         // per pixel of a row: the two votes
  std::vector<int> h0, h1;           // and their bins
  std::vector<float> onehot;         // AVX-512 path: per pixel, 16 lanes with both votes in their bins
  std::vector<std::uint8_t> split;   // AVX-512 path: 3 rows split into channels (fh_split_row_avx512)
  std::vector<std::int32_t> perm;    // AVX-512 path, per pixel of 16 and first bin: the one-hot permute
  std::vector<__mmask16> perm_mask;  // and its lanes (h and h + 1 mod bins)
  std::vector<float> row_cells;      // per (block column, cell column): the row's weighted votes
  std::vector<float> norm;           // a finished block row, value by value (fh_l2hys_batch)
  std::vector<float> block_rows;     // ring of block rows being summed: (block column, cell x, cell y, lanes)
};

bool fh_has_avx512() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                          __builtin_cpu_supports("avx512vbmi") && __builtin_cpu_supports("fma");
  return yes;
}

// Whether OpenCV's cartToPolar computes pixel x of a width-pixel row with its vector (fused) code.
bool fh_fused_atan(int x, int width) {
  const int chunk_begin = x / kFhAtanChunk * kFhAtanChunk;
  return std::min(width - chunk_begin, kFhAtanChunk) >= kFhVectorAtanMin;
}

// One pixel's two votes from its gradient, as OpenCV's computeGradient (scalar form).
void fh_votes_scalar(float dx, float dy, bool fused, float angle_scale, int bins, float& g0, float& g1, int& h0,
                     int& h1) {
  const float mag = std::sqrt(dx * dx + dy * dy);
  const float ax = std::fabs(dx), ay = std::fabs(dy);
  float a;
  if (fused) {  // the vector code: one polynomial, a product, then the selects
    const float c = std::min(ax, ay) / (std::max(ax, ay) + kCvAtanEps);
    const float cc = c * c;
    a = std::fma(std::fma(std::fma(cc, kCvAtanP7, kCvAtanP5), cc, kCvAtanP3), cc, kCvAtanP1) * c;
    if (!(ax >= ay)) a = 90.f - a;
  } else {  // the scalar code, as the compiler contracted it: 90 - poly * c is one fused step too
    const float c = ax >= ay ? ay / (ax + kCvAtanEps) : ax / (ay + kCvAtanEps);
    const float cc = c * c;
    const float poly = std::fma(std::fma(std::fma(kCvAtanP7, cc, kCvAtanP5), cc, kCvAtanP3), cc, kCvAtanP1);
    a = ax >= ay ? poly * c : std::fma(-poly, c, 90.f);
  }
  if (dx < 0) a = 180.f - a;
  if (dy < 0) a = 360.f - a;
  float t = (a * kFhDegToRad) * angle_scale - 0.5f;
  int h = static_cast<int>(std::floor(t));
  t -= static_cast<float>(h);
  g0 = mag * (1.f - t);
  g1 = mag * t;
  if (h < 0)
    h += bins;
  else if (h >= bins)
    h -= bins;
  h0 = h;
  h1 = h + 1 < bins ? h + 1 : 0;
}

// Pixels [begin, end) of a row: the channel choice and the votes, scalar. `simd_end`: OpenCV's 4-pixel loop
// covers x < simd_end (and keeps the lowest channel on a tie), its scalar tail the rest (the highest).
void fh_row_scalar(const std::uint8_t* prev, const std::uint8_t* cur, const std::uint8_t* next, int width, int begin,
                   int end, float angle_scale, int bins, FhScratch& s) {
  const int simd_end = width & ~3;
  for (int x = begin; x < end; ++x) {
    const int xl = x > 0 ? x - 1 : 1, xr = x < width - 1 ? x + 1 : width - 2;  // reflect-101
    float dx[3], dy[3], m[3];
    for (int c = 0; c < 3; ++c) {
      dx[c] = static_cast<float>(cur[3 * xr + c]) - static_cast<float>(cur[3 * xl + c]);
      dy[c] = static_cast<float>(next[3 * x + c]) - static_cast<float>(prev[3 * x + c]);
      m[c] = dx[c] * dx[c] + dy[c] * dy[c];  // exact: integers below 2^24
    }
    int best;
    if (x < simd_end) {
      best = m[2] > m[1] ? 2 : 1;
      if (!(std::max(m[2], m[1]) > m[0])) best = 0;
    } else {
      best = 2;
      if (m[best] < m[1]) best = 1;
      if (m[best] < m[0]) best = 0;
    }
    fh_votes_scalar(dx[best], dy[best], fh_fused_atan(x, width), angle_scale, bins, s.g0[x], s.g1[x], s.h0[x], s.h1[x]);
  }
}

#define VPRBENCH_FH_AVX512 __attribute__((target("avx512f,avx512bw,avx512vbmi,fma")))
// The AVX-512 code below uses the zero-masked forms with every lane on: GCC 12 warns (maybe-uninitialized)
// inside the plain ones.
constexpr __mmask16 kFhAll = 0xFFFF;
// Products that feed an addition are rounded on their own, as in OpenCV's code: the _round_ forms are never
// contracted into a fused multiply-add.
constexpr int kFhRound = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;

// One image row split into its three channels, each with a reflected pixel either side: planar[c][x + 1]
// is the row's pixel x; planar[c][0] and [width + 1] are pixels 1 and width - 2. Every plane has 64 bytes
// of slack after it, which the vector loops read (and this one writes) past the row.
VPRBENCH_FH_AVX512 void fh_split_row_avx512(const std::uint8_t* row, int width, std::uint8_t* const planar[3]) {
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

// 16 bytes from p, widened to int32.
VPRBENCH_FH_AVX512 inline __m512i fh_load16_avx512(const std::uint8_t* p) {
  return _mm512_maskz_cvtepu8_epi32(kFhAll, _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}

// Pixels [0, end) in groups of 16 (the last one partial; the arrays have 16 floats of slack): the channel
// choice (OpenCV's SIMD tie rule) and the votes (cartToPolar's fused vector atan): s.g0, s.g1 and the first
// bin s.h0. `up`, `mid` and `down` are split rows (fh_split_row_avx512).
VPRBENCH_FH_AVX512 void fh_row_avx512(std::uint8_t* const up[3], std::uint8_t* const mid[3],
                                      std::uint8_t* const down[3], int end, float angle_scale, int bins, FhScratch& s) {
  const __m512i bins_v = _mm512_set1_epi32(bins), zero_i = _mm512_setzero_si512();
  const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.f), half = _mm512_set1_ps(0.5f);
  const __m512 eps = _mm512_set1_ps(kCvAtanEps), p1 = _mm512_set1_ps(kCvAtanP1), p3 = _mm512_set1_ps(kCvAtanP3);
  const __m512 p5 = _mm512_set1_ps(kCvAtanP5), p7 = _mm512_set1_ps(kCvAtanP7), deg90 = _mm512_set1_ps(90.f);
  const __m512 deg180 = _mm512_set1_ps(180.f), deg360 = _mm512_set1_ps(360.f);
  const __m512 to_rad = _mm512_set1_ps(kFhDegToRad), scale = _mm512_set1_ps(angle_scale);
  float* __restrict g0s = s.g0.data();
  float* __restrict g1s = s.g1.data();
  std::int32_t* __restrict h0s = s.h0.data();
  for (int x0 = 0; x0 < end; x0 += 16) {
    __m512 dx[3], dy[3], m[3];
    for (int c = 0; c < 3; ++c) {
      dx[c] = _mm512_maskz_cvtepi32_ps(
          kFhAll, _mm512_sub_epi32(fh_load16_avx512(mid[c] + x0 + 2), fh_load16_avx512(mid[c] + x0)));
      dy[c] = _mm512_maskz_cvtepi32_ps(
          kFhAll, _mm512_sub_epi32(fh_load16_avx512(down[c] + x0 + 1), fh_load16_avx512(up[c] + x0 + 1)));
      m[c] = _mm512_add_ps(_mm512_mul_ps(dx[c], dx[c]), _mm512_mul_ps(dy[c], dy[c]));  // exact integers
    }
    // OpenCV's SIMD rule: channel 2 over 1 only when larger, then that over 0 only when larger.
    const __mmask16 take2 = _mm512_cmp_ps_mask(m[2], m[1], _CMP_GT_OQ);
    __m512 gx = _mm512_mask_blend_ps(take2, dx[1], dx[2]), gy = _mm512_mask_blend_ps(take2, dy[1], dy[2]);
    const __mmask16 over0 = _mm512_cmp_ps_mask(_mm512_maskz_max_ps(kFhAll, m[2], m[1]), m[0], _CMP_GT_OQ);
    gx = _mm512_mask_blend_ps(over0, dx[0], gx);
    gy = _mm512_mask_blend_ps(over0, dy[0], gy);
    const __m512 mag = _mm512_maskz_sqrt_ps(kFhAll, _mm512_add_ps(_mm512_mul_ps(gx, gx), _mm512_mul_ps(gy, gy)));
    // cartToPolar's vector atan. The products that feed a subtraction are rounded on their own (the
    // _round_ forms are never contracted into a fused multiply-add), as in OpenCV's code.
    const __m512 ax = _mm512_abs_ps(gx), ay = _mm512_abs_ps(gy);
    const __m512 c =
        _mm512_div_ps(_mm512_maskz_min_ps(kFhAll, ax, ay), _mm512_add_ps(_mm512_maskz_max_ps(kFhAll, ax, ay), eps));
    const __m512 cc = _mm512_mul_ps(c, c);
    const __m512 poly = _mm512_fmadd_ps(_mm512_fmadd_ps(_mm512_fmadd_ps(cc, p7, p5), cc, p3), cc, p1);
    __m512 a = _mm512_maskz_mul_round_ps(kFhAll, poly, c, kFhRound);
    a = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(ax, ay, _CMP_GE_OQ), _mm512_sub_ps(deg90, a), a);
    a = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(gx, zero, _CMP_LT_OQ), a, _mm512_sub_ps(deg180, a));
    a = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(gy, zero, _CMP_LT_OQ), a, _mm512_sub_ps(deg360, a));
    const __m512 angle = _mm512_maskz_mul_round_ps(kFhAll, a, to_rad, kFhRound);
    __m512 t = _mm512_sub_ps(_mm512_maskz_mul_round_ps(kFhAll, angle, scale, kFhRound), half);
    const __m512 fl = _mm512_maskz_roundscale_ps(kFhAll, t, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    __m512i h = _mm512_maskz_cvttps_epi32(kFhAll, fl);
    t = _mm512_sub_ps(t, fl);
    _mm512_storeu_ps(g0s + x0, _mm512_mul_ps(mag, _mm512_sub_ps(one, t)));
    _mm512_storeu_ps(g1s + x0, _mm512_mul_ps(mag, t));
    h = _mm512_mask_add_epi32(h, _mm512_cmplt_epi32_mask(h, zero_i), h, bins_v);
    h = _mm512_mask_sub_epi32(h, _mm512_cmpge_epi32_mask(h, bins_v), h, bins_v);
    _mm512_storeu_si512(h0s + x0, h);  // the second bin is h + 1 (mod bins): fh_onehot_avx512's table
  }
}

// The one-hot vote vectors of pixels [0, end) from their votes, one two-source permute each: lane h0 takes
// g0 and lane h0 + 1 (mod bins) takes g1 of the pixel, from 16 pixels' g0 and g1 (bins >= 2).
VPRBENCH_FH_AVX512 void fh_onehot_avx512(int end, int bins, FhScratch& s) {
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

// The default shape's row in one pass (one cell per block, the block 2 * S pixels, the stride S): each
// pixel's one-hot vote vector is made in a register (as fh_onehot_avx512) and added, weighted, to the 2
// blocks over it; block bx's weight of its pixel j is taps[j] (j = 0 .. 2 S - 1, all there). Pixel group g
// (pixels g S .. g S + S - 1) is the left half of block g and the right half of block g - 1, whose sum is
// written once both halves are in registers. All pixels of the row are the vector code's.
template <int S>
VPRBENCH_FH_AVX512 void fh_row_cells_fused_avx512(int width, int blocks, int bins, const FastHog::Tap* taps,
                                                  FhScratch& s) {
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

// rows[(slot, cy)] += w * row_cells[slot] for every slot of a block row.
VPRBENCH_FH_AVX512 void fh_add_row_avx512(const float* row_cells, std::size_t slots, int cells, int cy, float w,
                                          float* rows) {
  const __m512 wv = _mm512_set1_ps(w);
  for (std::size_t slot = 0; slot < slots; ++slot) {
    float* dst = rows + (slot * cells + cy) * 16;
    _mm512_storeu_ps(dst, _mm512_fmadd_ps(wv, _mm512_loadu_ps(row_cells + slot * 16), _mm512_loadu_ps(dst)));
  }
}

// One-hot vectors of the pixels [begin, end) that the scalar code did.
void fh_onehot_scalar(int begin, int end, FhScratch& s) {
  for (int x = begin; x < end; ++x) {
    float* v = s.onehot.data() + static_cast<std::size_t>(x) * 16;
    std::fill(v, v + 16, 0.f);
    v[s.h0[x]] += s.g0[x];
    v[s.h1[x]] += s.g1[x];
  }
}

// Cell column cx of every block of the row when its N taps are N consecutive pixels: the weights stay in
// registers and each tap is one fused multiply-add from memory (4 running sums hide its latency).
template <int N>
VPRBENCH_FH_AVX512 void fh_cell_column_avx512(const float* onehot, int blocks, int cells, int stride, int cx,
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
VPRBENCH_FH_AVX512 void fh_cell_column_any_avx512(const float* onehot, int blocks, int cells, int stride, int cx,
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

// The row's weighted votes per (block column, cell column), from the one-hot vectors.
void fh_row_cells_avx512(const float* onehot, int blocks, int cells, int stride, const FastHog::Tap* taps,
                         const int* tap_start, float* row_cells) {
  for (int cx = 0; cx < cells; ++cx) {
    const FastHog::Tap* t = taps + tap_start[cx];
    const int n = tap_start[cx + 1] - tap_start[cx];
    const bool consecutive = n > 0 && t[n - 1].index - t[0].index == n - 1;
    if (consecutive && n == 16)
      fh_cell_column_avx512<16>(onehot, blocks, cells, stride, cx, t, row_cells);
    else if (consecutive && n == 12)
      fh_cell_column_avx512<12>(onehot, blocks, cells, stride, cx, t, row_cells);
    else if (consecutive && n == 24)
      fh_cell_column_avx512<24>(onehot, blocks, cells, stride, cx, t, row_cells);
    else if (consecutive && n == 8)
      fh_cell_column_avx512<8>(onehot, blocks, cells, stride, cx, t, row_cells);
    else
      fh_cell_column_any_avx512(onehot, blocks, cells, stride, cx, t, n, row_cells);
  }
}

void fh_row_cells_scalar(const FhScratch& s, int blocks, int cells, int stride, int lanes, const FastHog::Tap* taps,
                         const int* tap_start, float* row_cells) {
  for (int bx = 0; bx < blocks; ++bx)
    for (int cx = 0; cx < cells; ++cx) {
      float* acc = row_cells + static_cast<std::size_t>(bx * cells + cx) * lanes;
      std::fill(acc, acc + lanes, 0.f);
      for (int k = tap_start[cx]; k < tap_start[cx + 1]; ++k) {
        const int x = bx * stride + taps[k].index;
        acc[s.h0[x]] += taps[k].weight * s.g0[x];
        acc[s.h1[x]] += taps[k].weight * s.g1[x];
      }
    }
}

// OpenCV's L2Hys with its order of summation (4 running partial sums, then the tail) and its epsilons, for
// `count` <= kFhL2HysBatch blocks at once: e[k * stride + b] is value k of block b, and the same operations
// run in the same order for each block, so the loops over b vectorise without changing any result. n >= 4.
// OpenCV's 4-wide loop clips with minps (NaN gives the threshold), its tail with std::min.
constexpr int kFhL2HysBatch = 16;
void fh_l2hys_batch(float* e, int n, std::size_t stride, int count) {
  float part[4][kFhL2HysBatch] = {}, sum[kFhL2HysBatch], scale[kFhL2HysBatch];
  const int groups = n / 4 * 4;
  for (int i = 0; i < groups; i += 4)
    for (int k = 0; k < 4; ++k) {
      const float* v = e + (i + k) * stride;
      for (int b = 0; b < count; ++b) part[k][b] += v[b] * v[b];
    }
  for (int b = 0; b < count; ++b) sum[b] = (part[0][b] + part[1][b]) + (part[2][b] + part[3][b]);
  for (int i = groups; i < n; ++i)
    for (int b = 0; b < count; ++b) sum[b] += e[i * stride + b] * e[i * stride + b];
  for (int b = 0; b < count; ++b) scale[b] = 1.f / (std::sqrt(sum[b]) + static_cast<float>(n) * 0.1f);
  for (auto& p : part) std::fill(p, p + kFhL2HysBatch, 0.f);
  for (int i = 0; i < groups; i += 4)
    for (int k = 0; k < 4; ++k) {
      float* v = e + (i + k) * stride;
      for (int b = 0; b < count; ++b) {
        const float x = v[b] * scale[b];
        v[b] = x < kFhL2HysClip ? x : kFhL2HysClip;
        part[k][b] += v[b] * v[b];
      }
    }
  for (int b = 0; b < count; ++b) sum[b] = (part[0][b] + part[1][b]) + (part[2][b] + part[3][b]);
  for (int i = groups; i < n; ++i) {
    float* v = e + i * stride;
    for (int b = 0; b < count; ++b) {
      v[b] = std::min(v[b] * scale[b], kFhL2HysClip);
      sum[b] += v[b] * v[b];
    }
  }
  for (int b = 0; b < count; ++b) scale[b] = 1.f / (std::sqrt(sum[b]) + 1e-3f);
  for (int i = 0; i < n; ++i) {
    float* v = e + i * stride;
    for (int b = 0; b < count; ++b) v[b] *= scale[b];
  }
}

// fh_l2hys_batch for 16 blocks in AVX-512 registers: the same operations in the same order per block
// (square roots and divisions are exactly rounded; min_ps(x, clip) is "x < clip ? x : clip" and
// min_ps(clip, x) is std::min(x, clip), NaN included).
VPRBENCH_FH_AVX512 void fh_l2hys_batch16_avx512(float* e, int n, std::size_t stride) {
  const __m512 clip = _mm512_set1_ps(kFhL2HysClip), one = _mm512_set1_ps(1.f);
  const int groups = n / 4 * 4;
  __m512 part[4] = {_mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps()};
  for (int i = 0; i < groups; i += 4)
    for (int k = 0; k < 4; ++k) {
      const __m512 v = _mm512_loadu_ps(e + (i + k) * stride);
      part[k] = _mm512_add_ps(part[k], _mm512_maskz_mul_round_ps(kFhAll, v, v, kFhRound));
    }
  __m512 sum = _mm512_add_ps(_mm512_add_ps(part[0], part[1]), _mm512_add_ps(part[2], part[3]));
  for (int i = groups; i < n; ++i) {
    const __m512 v = _mm512_loadu_ps(e + i * stride);
    sum = _mm512_add_ps(sum, _mm512_maskz_mul_round_ps(kFhAll, v, v, kFhRound));
  }
  __m512 scale = _mm512_div_ps(
      one, _mm512_add_ps(_mm512_maskz_sqrt_ps(kFhAll, sum), _mm512_set1_ps(static_cast<float>(n) * 0.1f)));
  for (auto& p : part) p = _mm512_setzero_ps();
  for (int i = 0; i < groups; i += 4)
    for (int k = 0; k < 4; ++k) {
      float* at = e + (i + k) * stride;
      const __m512 v = _mm512_maskz_min_ps(kFhAll, _mm512_mul_ps(_mm512_loadu_ps(at), scale), clip);
      _mm512_storeu_ps(at, v);
      part[k] = _mm512_add_ps(part[k], _mm512_maskz_mul_round_ps(kFhAll, v, v, kFhRound));
    }
  sum = _mm512_add_ps(_mm512_add_ps(part[0], part[1]), _mm512_add_ps(part[2], part[3]));
  for (int i = groups; i < n; ++i) {
    float* at = e + i * stride;
    const __m512 v = _mm512_maskz_min_ps(kFhAll, clip, _mm512_mul_ps(_mm512_loadu_ps(at), scale));
    _mm512_storeu_ps(at, v);
    sum = _mm512_add_ps(sum, _mm512_maskz_mul_round_ps(kFhAll, v, v, kFhRound));
  }
  scale = _mm512_div_ps(one, _mm512_add_ps(_mm512_maskz_sqrt_ps(kFhAll, sum), _mm512_set1_ps(1e-3f)));
  for (int i = 0; i < n; ++i) _mm512_storeu_ps(e + i * stride, _mm512_mul_ps(_mm512_loadu_ps(e + i * stride), scale));
}

}  // namespace

FastHog::FastHog(int size, int block, int stride, int cell, int bins)
    : size_(size), block_(block), stride_(stride), cell_(cell), bins_(bins) {
  blocks_ = (size - block) / stride + 1;
  cells_ = block / cell;
  lanes_ = bins <= 16 ? 16 : bins;
  angle_scale_ = static_cast<float>(bins / kCvPi);
  supported_ = cells_ * cells_ * bins >= 4 && bins <= 255;
  // OpenCV's window: exp(-((i - B/2)^2 + (j - B/2)^2) / (2 sigma^2)), sigma = (B + B) / 8, here as a product
  // of an x and a y factor; its cell weights are tents of the pixel's position in cell units.
  const float sigma = static_cast<float>((block + block) / 8.);
  const float g_scale = 1.f / (sigma * sigma * 2);
  const float half_block = static_cast<float>(block) * 0.5f;
  std::vector<std::vector<Tap>> per_cell(static_cast<std::size_t>(cells_));
  for (int j = 0; j < block; ++j) {
    float d = static_cast<float>(j) - half_block;
    d *= d;
    const float gauss = std::exp(-d * g_scale);
    float pos = (static_cast<float>(j) + 0.5f) / static_cast<float>(cell) - 0.5f;
    const int c0 = static_cast<int>(std::floor(pos));
    pos -= static_cast<float>(c0);
    if (c0 >= 0 && c0 < cells_ && 1.f - pos != 0.f) per_cell[c0].push_back({j, gauss * (1.f - pos)});
    if (c0 + 1 >= 0 && c0 + 1 < cells_ && pos != 0.f) per_cell[c0 + 1].push_back({j, gauss * pos});
  }
  x_tap_start_.push_back(0);
  for (const auto& taps : per_cell) {
    x_taps_.insert(x_taps_.end(), taps.begin(), taps.end());
    x_tap_start_.push_back(static_cast<int>(x_taps_.size()));
  }
  // The same factors by block row i, listed the other way round: the cells row i votes in.
  y_tap_start_.assign(static_cast<std::size_t>(block) + 1, 0);
  std::vector<std::vector<Tap>> per_row(static_cast<std::size_t>(block));
  for (int c = 0; c < cells_; ++c)
    for (int k = x_tap_start_[c]; k < x_tap_start_[c + 1]; ++k)
      per_row[x_taps_[k].index].push_back({c, x_taps_[k].weight});
  for (int i = 0; i < block; ++i) {
    y_taps_.insert(y_taps_.end(), per_row[i].begin(), per_row[i].end());
    y_tap_start_[i + 1] = static_cast<int>(y_taps_.size());
  }
}

bool FastHog::vectorised() const { return bins_ >= 2 && bins_ <= 16 && fh_has_avx512(); }

std::size_t FastHog::dims() const { return static_cast<std::size_t>(blocks_) * blocks_ * cells_ * cells_ * bins_; }

void FastHog::compute(const cv::Mat& bgr, float* out, Path path) const {
  if (!supported_) throw Error("hog: this HOG shape is left to OpenCV (FastHog::supported() is false)");
  if (bgr.type() != CV_8UC3 || bgr.rows != size_ || bgr.cols != size_)
    throw Error("hog: FastHog needs an 8-bit BGR image of " + std::to_string(size_) + " x " + std::to_string(size_) +
                " pixels");
  thread_local FhScratch s;
  const int width = size_;
  const bool vector = path == Path::kBest && vectorised();
  const std::size_t cells_per_block_row = static_cast<std::size_t>(blocks_) * cells_;
  const std::size_t padded = static_cast<std::size_t>(width) + 16;  // the vector code's slack
  s.g0.resize(padded);
  s.g1.resize(padded);
  s.h0.resize(padded);
  s.h1.resize(padded);
  if (vector) {
    s.onehot.resize(static_cast<std::size_t>(width) * 16);
    s.perm.assign(static_cast<std::size_t>(bins_) * 16 * 16, 0);
    s.perm_mask.resize(bins_);
    for (int h = 0; h < bins_; ++h) {
      const int h1 = (h + 1) % bins_;
      s.perm_mask[h] = static_cast<__mmask16>((1u << h) | (1u << h1));
      for (int p = 0; p < 16; ++p) {  // pixel p of 16: lane h takes g0[p], lane h1 takes g1[p] (source 2)
        s.perm[(p * bins_ + h) * 16 + h] = p;
        s.perm[(p * bins_ + h) * 16 + h1] = 16 + p;
      }
    }
  }
  s.row_cells.resize(cells_per_block_row * lanes_);
  const int ring = (block_ + stride_ - 1) / stride_;  // block rows that can be open at once
  const std::size_t block_row_floats = cells_per_block_row * cells_ * lanes_;
  s.block_rows.resize(block_row_floats * ring);
  s.norm.resize(static_cast<std::size_t>(blocks_) * cells_ * cells_ * bins_);

  // The vector code does the pixels [0, vector_end): inside OpenCV's 4-pixel loop (its tie rule) and where
  // cartToPolar is vectorised; the scalar code the rest.
  int vector_end = width & ~3;
  if (width % kFhAtanChunk != 0 && width % kFhAtanChunk < kFhVectorAtanMin)
    vector_end = std::min(vector_end, width / kFhAtanChunk * kFhAtanChunk);
  if (width < kFhVectorAtanMin) vector_end = 0;
  const std::size_t plane = static_cast<std::size_t>(width) + 2 + 64;
  if (vector) s.split.resize(plane * 9);
  // Row r of the image is split into slot r % 3 when first needed (rows y - 1, y and y + 1 are distinct
  // modulo 3, reflected ones included).
  auto split_rows = [&](int r) {
    std::uint8_t* base = s.split.data() + plane * 3 * (r % 3);
    return std::array<std::uint8_t*, 3>{base, base + plane, base + 2 * plane};
  };
  int split_next = 0;

  // The default shape (one 16-pixel cell per block, stride 8) has its own row kernel.
  const bool fused = vector && vector_end == width && cells_ == 1 && block_ == 16 && stride_ == 8 &&
                     x_tap_start_[1] == 16 && x_taps_[0].index == 0 && x_taps_[15].index == 15;

  const std::size_t step = bgr.step[0];
  for (int y = 0; y < width; ++y) {
    const int y_up = y > 0 ? y - 1 : 1, y_down = y < width - 1 ? y + 1 : width - 2;  // reflect-101
    const std::uint8_t* cur = bgr.data + step * y;
    const std::uint8_t* prev = bgr.data + step * y_up;
    const std::uint8_t* next = bgr.data + step * y_down;
    if (vector) {
      for (; split_next <= std::max(y, y_down); ++split_next)
        fh_split_row_avx512(bgr.data + step * split_next, width, split_rows(split_next).data());
      if (vector_end > 0)
        fh_row_avx512(split_rows(y_up).data(), split_rows(y).data(), split_rows(y_down).data(), vector_end,
                      angle_scale_, bins_, s);
      fh_row_scalar(prev, cur, next, width, vector_end, width, angle_scale_, bins_, s);
      if (fused) {
        fh_row_cells_fused_avx512<8>(width, blocks_, bins_, x_taps_.data(), s);
      } else {
        fh_onehot_avx512(vector_end, bins_, s);
        fh_onehot_scalar(vector_end, width, s);
        fh_row_cells_avx512(s.onehot.data(), blocks_, cells_, stride_, x_taps_.data(), x_tap_start_.data(),
                            s.row_cells.data());
      }
    } else {
      fh_row_scalar(prev, cur, next, width, 0, width, angle_scale_, bins_, s);
      fh_row_cells_scalar(s, blocks_, cells_, stride_, lanes_, x_taps_.data(), x_tap_start_.data(), s.row_cells.data());
    }
    // Add the row to every block row it lies in; a block row whose last row this is is finished.
    const int by_first = y >= block_ ? (y - block_) / stride_ + 1 : 0;
    const int by_last = std::min(y / stride_, blocks_ - 1);
    for (int by = by_first; by <= by_last; ++by) {
      const int i = y - by * stride_;
      float* rows = s.block_rows.data() + block_row_floats * (by % ring);
      if (i == 0) std::fill(rows, rows + block_row_floats, 0.f);
      for (int k = y_tap_start_[i]; k < y_tap_start_[i + 1]; ++k) {
        const int cy = y_taps_[k].index;
        const float w = y_taps_[k].weight;
        if (vector) {
          fh_add_row_avx512(s.row_cells.data(), cells_per_block_row, cells_, cy, w, rows);
          continue;
        }
        for (std::size_t slot = 0; slot < cells_per_block_row; ++slot) {
          const float* src = s.row_cells.data() + slot * lanes_;
          float* dst = rows + (slot * cells_ + cy) * lanes_;
          for (int b = 0; b < lanes_; ++b) dst[b] += w * src[b];
        }
      }
      if (i != block_ - 1) continue;
      // The finished block row, value by value across its blocks (s.norm[k * blocks + bx]), normalised and
      // written in OpenCV's order.
      const int hist = cells_ * cells_ * bins_;
      for (int bx = 0; bx < blocks_; ++bx) {
        const float* src = rows + static_cast<std::size_t>(bx) * cells_ * cells_ * lanes_;
        for (int cell = 0; cell < cells_ * cells_; ++cell)
          for (int b = 0; b < bins_; ++b)
            s.norm[static_cast<std::size_t>(cell * bins_ + b) * blocks_ + bx] = src[cell * lanes_ + b];
      }
      for (int bx = 0; bx < blocks_; bx += kFhL2HysBatch)
        if (vector && bx + kFhL2HysBatch <= blocks_)
          fh_l2hys_batch16_avx512(s.norm.data() + bx, hist, blocks_);
        else
          fh_l2hys_batch(s.norm.data() + bx, hist, blocks_, std::min(kFhL2HysBatch, blocks_ - bx));
      for (int bx = 0; bx < blocks_; ++bx) {
        float* dst = out + static_cast<std::size_t>(bx * blocks_ + by) * hist;
        for (int k = 0; k < hist; ++k) dst[k] = s.norm[static_cast<std::size_t>(k) * blocks_ + bx];
      }
    }
  }
}

}  // namespace vprbench
