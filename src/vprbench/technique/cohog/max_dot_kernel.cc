#include "vprbench/technique/cohog/max_dot_kernel.h"

#include <immintrin.h>

namespace vprbench::cohog {
namespace {

// 32 query rows (two vectors of 16) x NR ref rows: 2 x NR accumulators, summed over depth, then folded
// into the running max of each query row. NR = 12 leaves registers for the loads and the two maxima.
template <int NR>
__attribute__((target("avx512f"))) inline void tile(const float* at, int m_padded, int depth, const float* b,
                                                    __m512& max0, __m512& max1) {
  __m512 acc0[NR], acc1[NR];
#pragma GCC unroll 16
  for (int jj = 0; jj < NR; ++jj) {
    acc0[jj] = _mm512_setzero_ps();
    acc1[jj] = _mm512_setzero_ps();
  }
  for (int k = 0; k < depth; ++k) {
    const __m512 a0 = _mm512_loadu_ps(at + static_cast<std::ptrdiff_t>(k) * m_padded);
    const __m512 a1 = _mm512_loadu_ps(at + static_cast<std::ptrdiff_t>(k) * m_padded + 16);
#pragma GCC unroll 16
    for (int jj = 0; jj < NR; ++jj) {
      const __m512 bv = _mm512_set1_ps(b[jj * depth + k]);
      acc0[jj] = _mm512_fmadd_ps(a0, bv, acc0[jj]);
      acc1[jj] = _mm512_fmadd_ps(a1, bv, acc1[jj]);
    }
  }
#pragma GCC unroll 16
  for (int jj = 0; jj < NR; ++jj) {
    max0 = _mm512_mask_max_ps(max0, 0xFFFF, max0, acc0[jj]);  // masked form: GCC 12 warns on the plain one
    max1 = _mm512_mask_max_ps(max1, 0xFFFF, max1, acc1[jj]);
  }
}

template <int NR>
__attribute__((target("avx512f"))) void tail(const float* at, int m_padded, int depth, const float* b, int left,
                                             __m512& max0, __m512& max1) {
  if constexpr (NR > 0) {
    if (left == NR) return tile<NR>(at, m_padded, depth, b, max0, max1);
    return tail<NR - 1>(at, m_padded, depth, b, left, max0, max1);
  }
}

constexpr int kRefsPerTile = 12;

__attribute__((target("avx512f"))) void max_dots_avx512(const float* at, int m_padded, int depth, const float* b,
                                                        int n, float* best) {
  for (int i0 = 0; i0 < m_padded; i0 += kRowsPerGroup) {
    __m512 max0 = _mm512_set1_ps(-__builtin_inff()), max1 = max0;
    int j = 0;
    for (; j + kRefsPerTile <= n; j += kRefsPerTile)
      tile<kRefsPerTile>(at + i0, m_padded, depth, b + static_cast<std::ptrdiff_t>(j) * depth, max0, max1);
    if (j < n) tail<kRefsPerTile - 1>(at + i0, m_padded, depth, b + static_cast<std::ptrdiff_t>(j) * depth, n - j, max0, max1);
    _mm512_storeu_ps(best + i0, max0);
    _mm512_storeu_ps(best + i0 + 16, max1);
  }
}

// The float64 variant (the paper's float64 t_m row): 16 query rows (two vectors of 8) x 12 ref rows.
template <int NR>
__attribute__((target("avx512f"))) inline void tile64(const double* at, int m_padded, int depth, const double* b,
                                                      __m512d& max0, __m512d& max1) {
  __m512d acc0[NR], acc1[NR];
#pragma GCC unroll 16
  for (int jj = 0; jj < NR; ++jj) {
    acc0[jj] = _mm512_setzero_pd();
    acc1[jj] = _mm512_setzero_pd();
  }
  for (int k = 0; k < depth; ++k) {
    const __m512d a0 = _mm512_loadu_pd(at + static_cast<std::ptrdiff_t>(k) * m_padded);
    const __m512d a1 = _mm512_loadu_pd(at + static_cast<std::ptrdiff_t>(k) * m_padded + 8);
#pragma GCC unroll 16
    for (int jj = 0; jj < NR; ++jj) {
      const __m512d bv = _mm512_set1_pd(b[jj * depth + k]);
      acc0[jj] = _mm512_fmadd_pd(a0, bv, acc0[jj]);
      acc1[jj] = _mm512_fmadd_pd(a1, bv, acc1[jj]);
    }
  }
#pragma GCC unroll 16
  for (int jj = 0; jj < NR; ++jj) {
    max0 = _mm512_mask_max_pd(max0, 0xFF, max0, acc0[jj]);
    max1 = _mm512_mask_max_pd(max1, 0xFF, max1, acc1[jj]);
  }
}

template <int NR>
__attribute__((target("avx512f"))) void tail64(const double* at, int m_padded, int depth, const double* b, int left,
                                               __m512d& max0, __m512d& max1) {
  if constexpr (NR > 0) {
    if (left == NR) return tile64<NR>(at, m_padded, depth, b, max0, max1);
    return tail64<NR - 1>(at, m_padded, depth, b, left, max0, max1);
  }
}

__attribute__((target("avx512f"))) void max_dots_avx512(const double* at, int m_padded, int depth, const double* b,
                                                        int n, double* best) {
  for (int i0 = 0; i0 < m_padded; i0 += 16) {
    __m512d max0 = _mm512_set1_pd(-__builtin_inf()), max1 = max0;
    int j = 0;
    for (; j + kRefsPerTile <= n; j += kRefsPerTile)
      tile64<kRefsPerTile>(at + i0, m_padded, depth, b + static_cast<std::ptrdiff_t>(j) * depth, max0, max1);
    if (j < n) tail64<kRefsPerTile - 1>(at + i0, m_padded, depth, b + static_cast<std::ptrdiff_t>(j) * depth, n - j, max0, max1);
    _mm512_storeu_pd(best + i0, max0);
    _mm512_storeu_pd(best + i0 + 8, max1);
  }
}

}  // namespace

bool max_dot_kernel_available() {
  static const bool yes = __builtin_cpu_supports("avx512f");
  return yes;
}

void max_dots(const float* at, int m_padded, int depth, const float* b, int n, float* best) {
  max_dots_avx512(at, m_padded, depth, b, n, best);
}

void max_dots(const double* at, int m_padded, int depth, const double* b, int n, double* best) {
  max_dots_avx512(at, m_padded, depth, b, n, best);
}

}  // namespace vprbench::cohog
