#include "vprbench/technique/densevlad/nearest_word_kernel.h"

#include <immintrin.h>

namespace vprbench::densevlad {
namespace {

#define VPRBENCH_NEAREST_AVX512 __attribute__((target("avx512f")))

constexpr int kNearestVectors = kNearestWordWords / 16;  // 8 zmm of 16 words

// R rows x 128 words: R x 8 accumulators over the 128 dims; per dim, R broadcasts of x and 8 loads of
// the transposed words (R = 3 leaves registers for them: 24 + 3 + 1 of 32).
template <int R>
VPRBENCH_NEAREST_AVX512 inline void nearest_word_tile(const float* rows, const float* words_t, const float* half_norms,
                                                      int* nearest) {
  __m512 acc[R][kNearestVectors];
#pragma GCC unroll 8
  for (int r = 0; r < R; ++r)
#pragma GCC unroll 8
    for (int v = 0; v < kNearestVectors; ++v) acc[r][v] = _mm512_setzero_ps();
  for (int d = 0; d < kNearestWordDims; ++d) {
    __m512 x[R];
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) x[r] = _mm512_set1_ps(rows[r * kNearestWordDims + d]);
    const float* w = words_t + d * kNearestWordWords;
#pragma GCC unroll 8
    for (int v = 0; v < kNearestVectors; ++v) {
      const __m512 c = _mm512_loadu_ps(w + 16 * v);
#pragma GCC unroll 8
      for (int r = 0; r < R; ++r) acc[r][v] = _mm512_fmadd_ps(x[r], c, acc[r][v]);
    }
  }
#pragma GCC unroll 8
  for (int r = 0; r < R; ++r) {
    __m512 best = _mm512_set1_ps(-__builtin_inff());
#pragma GCC unroll 8
    for (int v = 0; v < kNearestVectors; ++v) {
      acc[r][v] = _mm512_sub_ps(acc[r][v], _mm512_loadu_ps(half_norms + 16 * v));
      best = _mm512_mask_max_ps(best, 0xFFFF, best, acc[r][v]);  // masked form: GCC 12 warns on the plain one
    }
    // Through memory rather than _mm512_reduce_max_ps, on which GCC 12 warns (-Wuninitialized, falsely).
    alignas(64) float lanes[16];
    _mm512_store_ps(lanes, best);
    float top = lanes[0];
    for (int j = 1; j < 16; ++j) top = lanes[j] > top ? lanes[j] : top;
    const __m512 top_v = _mm512_set1_ps(top);
    int index = 0;
    for (int v = 0; v < kNearestVectors; ++v) {
      const unsigned mask = _mm512_cmp_ps_mask(acc[r][v], top_v, _CMP_EQ_OQ);
      if (mask != 0) {
        index = 16 * v + __builtin_ctz(mask);  // the lowest word index reaching the max
        break;
      }
    }
    nearest[r] = index;
  }
}

VPRBENCH_NEAREST_AVX512 void nearest_words_avx512(const float* rows, int n, const float* words_t,
                                                  const float* half_norms, int* nearest) {
  int i = 0;
  for (; i + 3 <= n; i += 3) nearest_word_tile<3>(rows + i * kNearestWordDims, words_t, half_norms, nearest + i);
  if (n - i == 2) nearest_word_tile<2>(rows + i * kNearestWordDims, words_t, half_norms, nearest + i);
  if (n - i == 1) nearest_word_tile<1>(rows + i * kNearestWordDims, words_t, half_norms, nearest + i);
}

}  // namespace

bool nearest_word_kernel_available() { return __builtin_cpu_supports("avx512f"); }

void nearest_words_128(const float* rows, int n, const float* words_t, const float* half_norms, int* nearest) {
  nearest_words_avx512(rows, n, words_t, half_norms, nearest);
}

}  // namespace vprbench::densevlad
