#include "vprbench/technique/cohog/max_dot_kernel.h"

#include <immintrin.h>

namespace vprbench::cohog {
namespace {

// One kernel for float and double: what differs is only the AVX-512 vector and its intrinsics, so they
// sit in a small traits struct (`Lanes`) and the tiles below are written once.
#define VPRBENCH_AVX512 __attribute__((target("avx512f")))

struct FloatLanes {
  using Scalar = float;
  using Vector = __m512;
  static constexpr int kWidth = 16;
  static VPRBENCH_AVX512 inline Vector zero() { return _mm512_setzero_ps(); }
  static VPRBENCH_AVX512 inline Vector load(const float* p) { return _mm512_loadu_ps(p); }
  static VPRBENCH_AVX512 inline Vector broadcast(float x) { return _mm512_set1_ps(x); }
  static VPRBENCH_AVX512 inline Vector fma(Vector a, Vector b, Vector c) { return _mm512_fmadd_ps(a, b, c); }
  // Masked form: GCC 12 warns on the plain _mm512_max_ps.
  static VPRBENCH_AVX512 inline Vector max(Vector a, Vector b) { return _mm512_mask_max_ps(a, 0xFFFF, a, b); }
  static VPRBENCH_AVX512 inline void store(float* p, Vector v) { _mm512_storeu_ps(p, v); }
  static constexpr float minus_infinity() { return -__builtin_inff(); }
};

struct DoubleLanes {
  using Scalar = double;
  using Vector = __m512d;
  static constexpr int kWidth = 8;
  static VPRBENCH_AVX512 inline Vector zero() { return _mm512_setzero_pd(); }
  static VPRBENCH_AVX512 inline Vector load(const double* p) { return _mm512_loadu_pd(p); }
  static VPRBENCH_AVX512 inline Vector broadcast(double x) { return _mm512_set1_pd(x); }
  static VPRBENCH_AVX512 inline Vector fma(Vector a, Vector b, Vector c) { return _mm512_fmadd_pd(a, b, c); }
  static VPRBENCH_AVX512 inline Vector max(Vector a, Vector b) { return _mm512_mask_max_pd(a, 0xFF, a, b); }
  static VPRBENCH_AVX512 inline void store(double* p, Vector v) { _mm512_storeu_pd(p, v); }
  static constexpr double minus_infinity() { return -__builtin_inf(); }
};

// 2 vectors of query rows (32 floats or 16 doubles) x NR ref rows: 2 x NR accumulators, summed over
// depth, then folded into the running max of each query row. NR = 12 leaves registers for the loads and
// the two maxima.
template <class L, int NR>
VPRBENCH_AVX512 inline void tile(const typename L::Scalar* at, int m_padded, int depth, const typename L::Scalar* b,
                                 typename L::Vector& max0, typename L::Vector& max1) {
  typename L::Vector acc0[NR], acc1[NR];
#pragma GCC unroll 16
  for (int jj = 0; jj < NR; ++jj) {
    acc0[jj] = L::zero();
    acc1[jj] = L::zero();
  }
  for (int k = 0; k < depth; ++k) {
    const typename L::Vector a0 = L::load(at + static_cast<std::ptrdiff_t>(k) * m_padded);
    const typename L::Vector a1 = L::load(at + static_cast<std::ptrdiff_t>(k) * m_padded + L::kWidth);
#pragma GCC unroll 16
    for (int jj = 0; jj < NR; ++jj) {
      const typename L::Vector bv = L::broadcast(b[jj * depth + k]);
      acc0[jj] = L::fma(a0, bv, acc0[jj]);
      acc1[jj] = L::fma(a1, bv, acc1[jj]);
    }
  }
#pragma GCC unroll 16
  for (int jj = 0; jj < NR; ++jj) {
    max0 = L::max(max0, acc0[jj]);
    max1 = L::max(max1, acc1[jj]);
  }
}

// The last `left` (< NR) refs: the tile of exactly that width, so the accumulators stay in registers.
template <class L, int NR>
VPRBENCH_AVX512 void tail(const typename L::Scalar* at, int m_padded, int depth, const typename L::Scalar* b, int left,
                          typename L::Vector& max0, typename L::Vector& max1) {
  if constexpr (NR > 0) {
    if (left == NR) return tile<L, NR>(at, m_padded, depth, b, max0, max1);
    return tail<L, NR - 1>(at, m_padded, depth, b, left, max0, max1);
  }
}

constexpr int kRefsPerTile = 12;

template <class L>
VPRBENCH_AVX512 void max_dots_avx512(const typename L::Scalar* at, int m_padded, int depth, const typename L::Scalar* b,
                                     int n, typename L::Scalar* best) {
  constexpr int kGroup = 2 * L::kWidth;  // query rows per tile: float 32 (= kRowsPerGroup), double 16
  for (int i0 = 0; i0 < m_padded; i0 += kGroup) {
    typename L::Vector max0 = L::broadcast(L::minus_infinity()), max1 = max0;
    int j = 0;
    for (; j + kRefsPerTile <= n; j += kRefsPerTile)
      tile<L, kRefsPerTile>(at + i0, m_padded, depth, b + static_cast<std::ptrdiff_t>(j) * depth, max0, max1);
    if (j < n)
      tail<L, kRefsPerTile - 1>(at + i0, m_padded, depth, b + static_cast<std::ptrdiff_t>(j) * depth, n - j, max0,
                                max1);
    L::store(best + i0, max0);
    L::store(best + i0 + L::kWidth, max1);
  }
}

static_assert(2 * FloatLanes::kWidth == kRowsPerGroup, "a float tile covers one group of query rows");
static_assert(kRowsPerGroup % (2 * DoubleLanes::kWidth) == 0, "a group of query rows is whole double tiles");

#undef VPRBENCH_AVX512

}  // namespace

bool max_dot_kernel_available() {
  static const bool yes = __builtin_cpu_supports("avx512f");
  return yes;
}

void max_dots(const float* at, int m_padded, int depth, const float* b, int n, float* best) {
  max_dots_avx512<FloatLanes>(at, m_padded, depth, b, n, best);
}

void max_dots(const double* at, int m_padded, int depth, const double* b, int n, double* best) {
  max_dots_avx512<DoubleLanes>(at, m_padded, depth, b, n, best);
}

}  // namespace vprbench::cohog
