#include "vprbench/technique/cohog/cell_matcher.h"

#include <immintrin.h>

#include <algorithm>
#include <cstdlib>

namespace vprbench::cohog {
namespace {

constexpr int kCellHeader = 3;  // cells_y, cells_x, bins
constexpr int kCellLanes = 32;  // query cells of one cell row, two AVX-512 vectors (so W <= 32)
constexpr int kCellRefsPerTile = 8;

#define VPRBENCH_CELL_AVX512 __attribute__((target("avx512f")))

VPRBENCH_CELL_AVX512 inline __m512 cell_shift_down(__m512 lo, __m512 hi) {  // lanes 1.. of lo, then hi[0]
  // Masked form: GCC 12 warns on the plain _mm512_alignr_epi32 (its undefined pass-through).
  return _mm512_castsi512_ps(
      _mm512_mask_alignr_epi32(_mm512_setzero_si512(), 0xFFFF, _mm512_castps_si512(hi), _mm512_castps_si512(lo), 1));
}

// What one cell-row pair carries from one tile of ref cells to the next: the running max of the query
// block row (lanes = query blocks) and the vertical pair sum F of the previous ref cell, not yet combined.
struct CellRowState {
  __m512 best0, best1, carry0, carry1;
};

// NR consecutive ref cells x0.. of one cell-row pair (query cell row a, ref cell row a + d):
//   E = c_q(a, lanes) . c_r(a + d, x) for each ref cell x, in registers;
//   where `combine`: F = E + E(a - 1, x - 1 ... ) of the previous row pair (from `e_prev`), and for the ref
//   block x - 1: S = F(x - 1) + F(x) shifted one lane (the horizontal pairs), times that block's 1/norm,
//   into the running max;
//   E then replaces the previous row's in e_prev (read before written).
template <int NR>
VPRBENCH_CELL_AVX512 inline void cell_tile(const float* qrow, const float* rrow, int bins, int x0, bool combine,
                                           float* e_prev, const float* ref_inv, CellRowState& st) {
  __m512 acc0[NR], acc1[NR];
#pragma GCC unroll 8
  for (int j = 0; j < NR; ++j) {
    acc0[j] = _mm512_setzero_ps();
    acc1[j] = _mm512_setzero_ps();
  }
  const float* r = rrow + x0 * bins;
  for (int k = 0; k < bins; ++k) {
    const __m512 q0 = _mm512_loadu_ps(qrow + k * kCellLanes);
    const __m512 q1 = _mm512_loadu_ps(qrow + k * kCellLanes + 16);
#pragma GCC unroll 8
    for (int j = 0; j < NR; ++j) {
      const __m512 rv = _mm512_set1_ps(r[j * bins + k]);
      acc0[j] = _mm512_fmadd_ps(q0, rv, acc0[j]);
      acc1[j] = _mm512_fmadd_ps(q1, rv, acc1[j]);
    }
  }
  const __m512 zero = _mm512_setzero_ps();
#pragma GCC unroll 8
  for (int j = 0; j < NR; ++j) {
    float* slot = e_prev + (x0 + j) * kCellLanes;
    if (combine) {
      const __m512 f0 = _mm512_add_ps(_mm512_loadu_ps(slot), acc0[j]);
      const __m512 f1 = _mm512_add_ps(_mm512_loadu_ps(slot + 16), acc1[j]);
      if (x0 + j > 0) {
        const __m512 scale = _mm512_set1_ps(ref_inv[x0 + j - 1]);
        const __m512 s0 = _mm512_mul_ps(_mm512_add_ps(st.carry0, cell_shift_down(f0, f1)), scale);
        const __m512 s1 = _mm512_mul_ps(_mm512_add_ps(st.carry1, cell_shift_down(f1, zero)), scale);
        st.best0 = _mm512_mask_max_ps(st.best0, 0xFFFF, st.best0, s0);  // masked: GCC 12 warns on the plain one
        st.best1 = _mm512_mask_max_ps(st.best1, 0xFFFF, st.best1, s1);
      }
      st.carry0 = f0;
      st.carry1 = f1;
    }
    _mm512_storeu_ps(slot, acc0[j]);
    _mm512_storeu_ps(slot + 16, acc1[j]);
  }
}

// The last `left` (< kCellRefsPerTile) ref cells of a row: a tile of exactly that width.
template <int NR>
VPRBENCH_CELL_AVX512 void cell_tail(const float* qrow, const float* rrow, int bins, int x0, int left, bool combine,
                                    float* e_prev, const float* ref_inv, CellRowState& st) {
  if constexpr (NR > 0) {
    if (left == NR) return cell_tile<NR>(qrow, rrow, bins, x0, combine, e_prev, ref_inv, st);
    return cell_tail<NR - 1>(qrow, rrow, bins, x0, left, combine, e_prev, ref_inv, st);
  }
}

// best[yq * 32 + xq] = max over ref blocks of (cell sums) / |r_j|, the query's 1/norm not yet applied.
// e_prev: a 32 x 32 scratch tile (the previous cell-row pair's E along the diagonal).
VPRBENCH_CELL_AVX512 void cell_kernel(const float* qt, int cells_y, int cells_x, int bins, const float* ref_cells,
                                      const float* ref_inv, float* best, float* e_prev) {
  const int blocks_y = cells_y - 1, blocks_x = cells_x - 1;
  const __m512 minus_inf = _mm512_set1_ps(-__builtin_inff());
  for (int i = 0; i < blocks_y * kCellLanes; i += 16) _mm512_storeu_ps(best + i, minus_inf);
  for (int d = -(blocks_y - 1); d <= blocks_y - 1; ++d) {
    const int a_first = std::max(0, -d), a_last = std::min(blocks_y - 1, blocks_y - 1 - d) + 1;
    for (int a = a_first; a <= a_last; ++a) {
      const float* qrow = qt + static_cast<std::ptrdiff_t>(a) * bins * kCellLanes;
      const float* rrow = ref_cells + static_cast<std::ptrdiff_t>(a + d) * cells_x * bins;
      const bool combine = a > a_first;  // block rows (a - 1, a - 1 + d)
      float* row_best = best + static_cast<std::ptrdiff_t>(a - 1) * kCellLanes;
      const float* inv = ref_inv + static_cast<std::ptrdiff_t>(a - 1 + d) * blocks_x;
      CellRowState st{minus_inf, minus_inf, minus_inf, minus_inf};
      if (combine) {
        st.best0 = _mm512_loadu_ps(row_best);
        st.best1 = _mm512_loadu_ps(row_best + 16);
      }
      int x = 0;
      for (; x + kCellRefsPerTile <= cells_x; x += kCellRefsPerTile)
        cell_tile<kCellRefsPerTile>(qrow, rrow, bins, x, combine, e_prev, inv, st);
      if (x < cells_x) cell_tail<kCellRefsPerTile - 1>(qrow, rrow, bins, x, cells_x - x, combine, e_prev, inv, st);
      if (combine) {
        _mm512_storeu_ps(row_best, st.best0);
        _mm512_storeu_ps(row_best + 16, st.best1);
      }
    }
  }
}

// The same kernel in float64, for the float64 t_m row (the original matches in float64): 32 query cells in four
// vectors of 8 lanes, tiles of 4 ref cells (4 x 4 accumulators fit the registers). Same products and sums as
// the float32 kernel, in float64.
constexpr int kCellRefsPerTile64 = 4;
constexpr int kCellVectors64 = kCellLanes / 8;

VPRBENCH_CELL_AVX512 inline __m512d cell_shift_down64(__m512d lo, __m512d hi) {  // lanes 1.. of lo, then hi[0]
  return _mm512_castsi512_pd(
      _mm512_mask_alignr_epi64(_mm512_setzero_si512(), 0xFF, _mm512_castpd_si512(hi), _mm512_castpd_si512(lo), 1));
}

struct CellRowState64 {
  __m512d best[kCellVectors64], carry[kCellVectors64];
};

template <int NR>
VPRBENCH_CELL_AVX512 inline void cell_tile64(const double* qrow, const double* rrow, int bins, int x0, bool combine,
                                             double* e_prev, const double* ref_inv, CellRowState64& st) {
  __m512d acc[NR][kCellVectors64];
#pragma GCC unroll 4
  for (int j = 0; j < NR; ++j)
#pragma GCC unroll 4
    for (int v = 0; v < kCellVectors64; ++v) acc[j][v] = _mm512_setzero_pd();
  const double* r = rrow + x0 * bins;
  for (int k = 0; k < bins; ++k) {
    __m512d q[kCellVectors64];
#pragma GCC unroll 4
    for (int v = 0; v < kCellVectors64; ++v) q[v] = _mm512_loadu_pd(qrow + k * kCellLanes + 8 * v);
#pragma GCC unroll 4
    for (int j = 0; j < NR; ++j) {
      const __m512d rv = _mm512_set1_pd(r[j * bins + k]);
#pragma GCC unroll 4
      for (int v = 0; v < kCellVectors64; ++v) acc[j][v] = _mm512_fmadd_pd(q[v], rv, acc[j][v]);
    }
  }
  const __m512d zero = _mm512_setzero_pd();
#pragma GCC unroll 4
  for (int j = 0; j < NR; ++j) {
    double* slot = e_prev + (x0 + j) * kCellLanes;
    if (combine) {
      __m512d f[kCellVectors64];
#pragma GCC unroll 4
      for (int v = 0; v < kCellVectors64; ++v) f[v] = _mm512_add_pd(_mm512_loadu_pd(slot + 8 * v), acc[j][v]);
      if (x0 + j > 0) {
        const __m512d scale = _mm512_set1_pd(ref_inv[x0 + j - 1]);
#pragma GCC unroll 4
        for (int v = 0; v < kCellVectors64; ++v) {
          const __m512d next = v + 1 < kCellVectors64 ? f[std::min(v + 1, kCellVectors64 - 1)] : zero;
          const __m512d sum = _mm512_mul_pd(_mm512_add_pd(st.carry[v], cell_shift_down64(f[v], next)), scale);
          st.best[v] = _mm512_mask_max_pd(st.best[v], 0xFF, st.best[v], sum);
        }
      }
#pragma GCC unroll 4
      for (int v = 0; v < kCellVectors64; ++v) st.carry[v] = f[v];
    }
#pragma GCC unroll 4
    for (int v = 0; v < kCellVectors64; ++v) _mm512_storeu_pd(slot + 8 * v, acc[j][v]);
  }
}

template <int NR>
VPRBENCH_CELL_AVX512 void cell_tail64(const double* qrow, const double* rrow, int bins, int x0, int left, bool combine,
                                      double* e_prev, const double* ref_inv, CellRowState64& st) {
  if constexpr (NR > 0) {
    if (left == NR) return cell_tile64<NR>(qrow, rrow, bins, x0, combine, e_prev, ref_inv, st);
    return cell_tail64<NR - 1>(qrow, rrow, bins, x0, left, combine, e_prev, ref_inv, st);
  }
}

VPRBENCH_CELL_AVX512 void cell_kernel64(const double* qt, int cells_y, int cells_x, int bins, const double* ref_cells,
                                        const double* ref_inv, double* best, double* e_prev) {
  const int blocks_y = cells_y - 1, blocks_x = cells_x - 1;
  const __m512d minus_inf = _mm512_set1_pd(-__builtin_inf());
  for (int i = 0; i < blocks_y * kCellLanes; i += 8) _mm512_storeu_pd(best + i, minus_inf);
  for (int d = -(blocks_y - 1); d <= blocks_y - 1; ++d) {
    const int a_first = std::max(0, -d), a_last = std::min(blocks_y - 1, blocks_y - 1 - d) + 1;
    for (int a = a_first; a <= a_last; ++a) {
      const double* qrow = qt + static_cast<std::ptrdiff_t>(a) * bins * kCellLanes;
      const double* rrow = ref_cells + static_cast<std::ptrdiff_t>(a + d) * cells_x * bins;
      const bool combine = a > a_first;
      double* row_best = best + static_cast<std::ptrdiff_t>(a - 1) * kCellLanes;
      const double* inv = ref_inv + static_cast<std::ptrdiff_t>(a - 1 + d) * blocks_x;
      CellRowState64 st;
      for (int v = 0; v < kCellVectors64; ++v) {
        st.best[v] = combine ? _mm512_loadu_pd(row_best + 8 * v) : minus_inf;
        st.carry[v] = minus_inf;
      }
      int x = 0;
      for (; x + kCellRefsPerTile64 <= cells_x; x += kCellRefsPerTile64)
        cell_tile64<kCellRefsPerTile64>(qrow, rrow, bins, x, combine, e_prev, inv, st);
      if (x < cells_x) cell_tail64<kCellRefsPerTile64 - 1>(qrow, rrow, bins, x, cells_x - x, combine, e_prev, inv, st);
      if (combine)
        for (int v = 0; v < kCellVectors64; ++v) _mm512_storeu_pd(row_best + 8 * v, st.best[v]);
    }
  }
}

#undef VPRBENCH_CELL_AVX512

// The view of a factors row whose elements are T (`cv_type` CV_32F or CV_64F); empty when malformed.
template <typename T, typename View>
View const_cell_view(const cv::Mat& factors, int cv_type) {
  View v;
  if (factors.empty() || factors.type() != cv_type || factors.rows != 1 || factors.cols < kCellHeader ||
      !factors.isContinuous())
    return v;
  const T* p = factors.ptr<T>();
  const int cy = static_cast<int>(p[0]), cx = static_cast<int>(p[1]), bins = static_cast<int>(p[2]);
  if (cy < 2 || cx < 2 || bins < 1 || factors.cols != kCellHeader + cy * cx * bins + (cy - 1) * (cx - 1)) return v;
  v.cells_y = cy;
  v.cells_x = cx;
  v.bins = bins;
  v.cells = p + kCellHeader;
  v.inv_norms = v.cells + static_cast<std::ptrdiff_t>(cy) * cx * bins;
  return v;
}

template <typename View>
bool cell_grid_fits_kernel(const View& f) {
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  return avx512 && f.cells_y >= 2 && f.cells_x >= 2 && f.cells_x <= kCellLanes;
}

// A query's cells transposed per cell row and bin into 32 lanes, and the kernel's work rows, zeroed.
template <typename T, typename View>
void prepare_cell_query(const View& query, std::vector<T>& transposed, std::vector<T>& work) {
  const int cy = query.cells_y, cx = query.cells_x, bins = query.bins;
  transposed.assign(static_cast<std::size_t>(cy) * bins * kCellLanes, T(0));
  for (int a = 0; a < cy; ++a)
    for (int x = 0; x < cx; ++x)
      for (int k = 0; k < bins; ++k)
        transposed[(static_cast<std::size_t>(a) * bins + k) * kCellLanes + x] =
            query.cells[(static_cast<std::size_t>(a) * cx + x) * bins + k];
  work.assign(static_cast<std::size_t>(cy - 1) * kCellLanes + kCellLanes * kCellLanes, T(0));
}

// The kernel's per-block maxima against `ref`, scaled by the query blocks' 1/norm, into best (row-major).
template <typename T, typename View, typename Kernel>
void cell_max_dots(const View& query, const std::vector<T>& transposed, std::vector<T>& work, const View& ref, T* best,
                   Kernel kernel) {
  const int cy = query.cells_y, cx = query.cells_x, by = cy - 1, bx = cx - 1;
  T* row_best = work.data();
  T* e_prev = row_best + static_cast<std::ptrdiff_t>(by) * kCellLanes;
  kernel(transposed.data(), cy, cx, query.bins, ref.cells, ref.inv_norms, row_best, e_prev);
  for (int y = 0; y < by; ++y)
    for (int x = 0; x < bx; ++x) best[y * bx + x] = row_best[y * kCellLanes + x] * query.inv_norms[y * bx + x];
}

}  // namespace

cv::Mat make_cell_factors(int cells_y, int cells_x, int bins) {
  const int n = kCellHeader + cells_y * cells_x * bins + (cells_y - 1) * (cells_x - 1);
  cv::Mat out(1, n, CV_32F, cv::Scalar(0));
  auto* p = out.ptr<float>();
  p[0] = static_cast<float>(cells_y);
  p[1] = static_cast<float>(cells_x);
  p[2] = static_cast<float>(bins);
  return out;
}

CellFactorsView cell_factors_view(cv::Mat& factors) {
  const ConstCellFactorsView c = cell_factors_view(static_cast<const cv::Mat&>(factors));
  CellFactorsView v;
  v.cells_y = c.cells_y;
  v.cells_x = c.cells_x;
  v.bins = c.bins;
  v.cells = const_cast<float*>(c.cells);
  v.inv_norms = const_cast<float*>(c.inv_norms);
  return v;
}

ConstCellFactorsView cell_factors_view(const cv::Mat& factors) {
  return const_cell_view<float, ConstCellFactorsView>(factors, CV_32F);
}

bool cell_kernel_available(const ConstCellFactorsView& f) { return cell_grid_fits_kernel(f); }

CellQuery::CellQuery(const ConstCellFactorsView& query) : query_(query) {
  prepare_cell_query(query, transposed_, work_);
}

void CellQuery::max_dots(const ConstCellFactorsView& ref, float* best) const {
  cell_max_dots(query_, transposed_, work_, ref, best, cell_kernel);
}

ConstCellFactorsView64 cell_factors_view64(const cv::Mat& factors) {
  return const_cell_view<double, ConstCellFactorsView64>(factors, CV_64F);
}

bool cell_kernel_available(const ConstCellFactorsView64& f) { return cell_grid_fits_kernel(f); }

CellQuery64::CellQuery64(const ConstCellFactorsView64& query) : query_(query) {
  prepare_cell_query(query, transposed_, work_);
}

void CellQuery64::max_dots(const ConstCellFactorsView64& ref, double* best) const {
  cell_max_dots(query_, transposed_, work_, ref, best, cell_kernel64);
}

double cell_match_flops_per_pair(int cells_y, int cells_x, int bins) {
  const double by = cells_y - 1, bx = cells_x - 1;
  double products = 0;  // E tiles: one per cell-row pair along each diagonal
  for (int d = -(cells_y - 2); d <= cells_y - 2; ++d) products += by - std::abs(d) + 1;
  return products * 2.0 * bins * kCellLanes * cells_x + by * by * bx * kCellLanes * 4.0;
}

}  // namespace vprbench::cohog
