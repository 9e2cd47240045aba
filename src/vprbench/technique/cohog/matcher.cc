#include "vprbench/technique/cohog/matcher.h"

#include <cblas.h>
#include <immintrin.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "vprbench/core/error.h"
#include "vprbench/core/parallel.h"
#include "vprbench/technique/cohog/cell_matcher.h"
#include "vprbench/technique/cohog/max_dot_kernel.h"

namespace vprbench::cohog {
namespace {

// Writes the seconds since `start` into *seconds (when not null) at the end of a query's row, however the row
// ends (a blank query's early continue included).
struct RowTimer {
  double* seconds;
  std::chrono::steady_clock::time_point start;
  ~RowTimer() {
    if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

bool is_blank(const Descriptor& d) {
  if (d.values.empty()) return true;
  return d.values.depth() == CV_32F ? std::isnan(d.values.at<float>(0, 0)) : std::isnan(d.values.at<double>(0, 0));
}

// The largest of n values (no NaN: blank images never reach the GEMM).
float row_max_scalar(const float* v, int n) {
  float m = v[0];
  for (int i = 1; i < n; ++i) m = v[i] > m ? v[i] : m;
  return m;
}

__attribute__((target("avx2"))) float row_max_avx2(const float* v, int n) {
  if (n < 32) return row_max_scalar(v, n);
  __m256 m0 = _mm256_loadu_ps(v), m1 = _mm256_loadu_ps(v + 8), m2 = _mm256_loadu_ps(v + 16),
         m3 = _mm256_loadu_ps(v + 24);
  int i = 32;
  for (; i + 32 <= n; i += 32) {
    m0 = _mm256_max_ps(m0, _mm256_loadu_ps(v + i));
    m1 = _mm256_max_ps(m1, _mm256_loadu_ps(v + i + 8));
    m2 = _mm256_max_ps(m2, _mm256_loadu_ps(v + i + 16));
    m3 = _mm256_max_ps(m3, _mm256_loadu_ps(v + i + 24));
  }
  const __m256 m = _mm256_max_ps(_mm256_max_ps(m0, m1), _mm256_max_ps(m2, m3));
  alignas(32) float lanes[8];
  _mm256_store_ps(lanes, m);
  float best = lanes[0];
  for (int k = 1; k < 8; ++k) best = std::max(best, lanes[k]);
  for (; i < n; ++i) best = std::max(best, v[i]);
  return best;
}

double row_max(const double* v, int n) {
  double m = v[0];
  for (int i = 1; i < n; ++i) m = v[i] > m ? v[i] : m;
  return m;
}

float row_max(const float* v, int n) {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2 ? row_max_avx2(v, n) : row_max_scalar(v, n);
}

// C (m x n) = A (m x k) * B^T, B being n x k; all row-major.
void gemm_abt(int m, int n, int k, const float* a, const float* b, float* c) {
  cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasTrans, m, n, k, 1.0f, a, k, b, k, 0.0f, c, n);
}
void gemm_abt(int m, int n, int k, const double* a, const double* b, double* c) {
  cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, m, n, k, 1.0, a, k, b, k, 0.0, c, n);
}

// The shared-cell kernel's view and prepared query for descriptors of element type T (float32, or float64 for the
// float64 t_m row: CohogTechnique::to_float64 converts the factors too).
template <typename T>
struct SharedCell;
template <>
struct SharedCell<float> {
  using Query = CellQuery;
  static ConstCellFactorsView view(const cv::Mat& aux) { return cell_factors_view(aux); }
};
template <>
struct SharedCell<double> {
  using Query = CellQuery64;
  static ConstCellFactorsView64 view(const cv::Mat& aux) { return cell_factors_view64(aux); }
};

// Whether every non-blank descriptor of the batch carries cell factors of one grid that the shared-cell
// kernel handles, each matching its own block count.
template <typename T>
bool cells_match(const std::vector<Descriptor>& queries, std::size_t q_begin, std::size_t q_end,
                 const std::vector<bool>& query_blank, const std::vector<Descriptor>& refs,
                 const std::vector<bool>& ref_blank) {
  int cy = -1, cx = -1, bins = -1;
  auto fits = [&](const Descriptor& d) {
    const auto v = SharedCell<T>::view(d.aux);
    if (v.cells_y == 0 || (v.cells_y - 1) * (v.cells_x - 1) != d.values.rows || 4 * v.bins != d.values.cols)
      return false;
    if (cy < 0) {
      cy = v.cells_y;
      cx = v.cells_x;
      bins = v.bins;
      if (!cell_kernel_available(v)) return false;
    }
    return v.cells_y == cy && v.cells_x == cx && v.bins == bins;
  };
  for (std::size_t q = q_begin; q < q_end; ++q)
    if (!query_blank[q - q_begin] && !fits(queries[q])) return false;
  for (std::size_t r = 0; r < refs.size(); ++r)
    if (!ref_blank[r] && !fits(refs[r])) return false;
  return cy > 0;
}

template <typename T>
void match_range_typed(const std::vector<Descriptor>& queries, std::size_t q_begin, std::size_t q_end,
                       const std::vector<Descriptor>& refs, double* out, std::size_t out_stride, double* row_seconds,
                       MatchKernel kernel) {
  const std::size_t num_q = q_end - q_begin, num_r = refs.size();
  const int depth = queries[q_begin].values.cols;
  for (const auto& ref : refs)
    if (ref.values.cols != depth || ref.values.depth() != queries[q_begin].values.depth() || !ref.values.isContinuous())
      throw Error("cohog: query and reference descriptors differ in depth or type");

  // Stack the kept blocks of the batch's queries.
  std::vector<T> rows;
  std::vector<double> row_weight;
  std::vector<std::size_t> row_query;
  std::vector<float> weight_sum(num_q, 0.0f);  // the original sums the float32 goodness in float32
  std::vector<bool> query_blank(num_q, false);
  for (std::size_t q = 0; q < num_q; ++q) {
    const Descriptor& d = queries[q_begin + q];
    if (is_blank(d)) {
      query_blank[q] = true;
      continue;
    }
    for (int i = 0; i < d.values.rows; ++i) {
      const float w = d.weights.empty() ? 1.0f : d.weights.at<float>(0, i);
      weight_sum[q] += w;
      if (w == 0) continue;
      const T* src = d.values.ptr<T>(i);
      rows.insert(rows.end(), src, src + depth);
      row_weight.push_back(w);
      row_query.push_back(q);
    }
  }
  std::vector<bool> ref_blank(num_r);
  int max_ref_blocks = 1;
  for (std::size_t r = 0; r < num_r; ++r) {
    ref_blank[r] = is_blank(refs[r]);
    max_ref_blocks = std::max(max_ref_blocks, refs[r].values.rows);
  }

  // Weighted mean per (query, ref), rounded to float32 as the original's confusion_vector; NaN cases.
  auto finish = [&](const std::vector<double>& sums) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t q = 0; q < num_q; ++q)
      for (std::size_t r = 0; r < num_r; ++r) {
        double& cell = out[q * out_stride + r];
        if (query_blank[q] || ref_blank[r] || weight_sum[q] == 0) {
          cell = nan;
          continue;
        }
        cell = static_cast<double>(static_cast<float>(sums[q * num_r + r] / static_cast<double>(weight_sum[q])));
      }
  };

  std::vector<double> sums(num_q * num_r, 0.0);
  const std::size_t total_rows = row_weight.size();
  {
    if (kernel == MatchKernel::kAuto && total_rows > 0 &&
        cells_match<T>(queries, q_begin, q_end, query_blank, refs, ref_blank)) {
      // Shared-cell kernel (in T: float64 for the float64 t_m row): one query at a time against each ref, the
      // kept blocks summed in the block matcher's order.
      std::vector<T> best(static_cast<std::size_t>(queries[q_begin].values.rows));
      for (std::size_t q = 0; q < num_q; ++q) {
        const RowTimer timer{row_seconds ? row_seconds + q : nullptr, std::chrono::steady_clock::now()};
        const Descriptor& d = queries[q_begin + q];
        if (query_blank[q] || weight_sum[q] == 0) continue;
        const typename SharedCell<T>::Query query(SharedCell<T>::view(d.aux));
        std::vector<std::pair<std::size_t, double>> kept;  // (block, goodness) of the kept blocks, in order
        for (int i = 0; i < d.values.rows; ++i) {
          const float w = d.weights.empty() ? 1.0f : d.weights.at<float>(0, i);
          if (w != 0) kept.emplace_back(static_cast<std::size_t>(i), static_cast<double>(w));
        }
        for (std::size_t r = 0; r < num_r; ++r) {
          if (ref_blank[r]) continue;
          query.max_dots(SharedCell<T>::view(refs[r].aux), best.data());
          double sum = 0;
          for (const auto& [i, w] : kept) sum += w * best[i];
          sums[q * num_r + r] = sum;
        }
      }
      return finish(sums);
    }
    if (kernel != MatchKernel::kSgemm && max_dot_kernel_available() && total_rows > 0) {
      // Fused kernel: the batch's rows transposed once, then one pass per ref.
      const std::size_t padded = (total_rows + kRowsPerGroup - 1) / kRowsPerGroup * kRowsPerGroup;
      std::vector<T> at(padded * static_cast<std::size_t>(depth), T(0));
      for (std::size_t i = 0; i < total_rows; ++i)
        for (int k = 0; k < depth; ++k)
          at[static_cast<std::size_t>(k) * padded + i] =
              rows[i * static_cast<std::size_t>(depth) + static_cast<std::size_t>(k)];
      std::vector<T> best(padded);
      for (std::size_t r = 0; r < num_r; ++r) {
        if (ref_blank[r]) continue;
        max_dots(at.data(), static_cast<int>(padded), depth, refs[r].values.ptr<T>(), refs[r].values.rows, best.data());
        for (std::size_t i = 0; i < total_rows; ++i) sums[row_query[i] * num_r + r] += row_weight[i] * best[i];
      }
      return finish(sums);
    }
  }
  std::vector<T> tile(static_cast<std::size_t>(kTileRows) * static_cast<std::size_t>(max_ref_blocks));
  for (std::size_t t0 = 0; t0 < total_rows; t0 += kTileRows) {
    const int m = static_cast<int>(std::min<std::size_t>(kTileRows, total_rows - t0));
    const T* a = rows.data() + t0 * static_cast<std::size_t>(depth);
    for (std::size_t r = 0; r < num_r; ++r) {
      if (ref_blank[r]) continue;
      const int n = refs[r].values.rows;
      gemm_abt(m, n, depth, a, refs[r].values.ptr<T>(), tile.data());
      for (int i = 0; i < m; ++i) {
        const double best = row_max(tile.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(n), n);
        sums[row_query[t0 + i] * num_r + r] += row_weight[t0 + i] * best;
      }
    }
  }
  finish(sums);
}

// Whether match_range takes the shared-cell kernel for these float32 descriptors (kAuto, every one with cells).
bool shared_cell_kernel_matches(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs,
                                MatchKernel kernel) {
  if (kernel != MatchKernel::kAuto || queries.empty() || refs.empty() || queries.front().values.depth() != CV_32F)
    return false;
  std::vector<bool> query_blank(queries.size()), ref_blank(refs.size());
  for (std::size_t q = 0; q < queries.size(); ++q) query_blank[q] = is_blank(queries[q]);
  for (std::size_t r = 0; r < refs.size(); ++r) ref_blank[r] = is_blank(refs[r]);
  return cells_match<float>(queries, 0, queries.size(), query_blank, refs, ref_blank);
}

std::size_t kept_blocks(const Descriptor& d) {
  if (is_blank(d)) return 0;
  if (d.weights.empty()) return static_cast<std::size_t>(d.values.rows);
  return static_cast<std::size_t>(cv::countNonZero(d.weights));
}

}  // namespace

void match_range(const std::vector<Descriptor>& queries, std::size_t q_begin, std::size_t q_end,
                 const std::vector<Descriptor>& refs, double* out, std::size_t out_stride, double* row_seconds,
                 MatchKernel kernel) {
  if (q_begin >= q_end || refs.empty()) return;
  const int depth = queries[q_begin].values.depth();
  if (depth == CV_32F)
    return match_range_typed<float>(queries, q_begin, q_end, refs, out, out_stride, row_seconds, kernel);
  if (depth == CV_64F)
    return match_range_typed<double>(queries, q_begin, q_end, refs, out, out_stride, row_seconds, kernel);
  throw Error("cohog: descriptor must be float32 or float64");
}

void match_all_threads(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs, double* out,
                       int threads, Progress* progress, double* row_seconds, MatchKernel kernel) {
  // Batches of consecutive queries holding about kBatchRows kept blocks: large GEMM tiles, enough tasks
  // to keep every thread busy to the end. The shared-cell kernel matches one query at a time anyway: there a
  // task is one query, so that the threads finish within one query's time of each other.
  const bool one_query_tasks = shared_cell_kernel_matches(queries, refs, kernel);
  std::vector<std::size_t> starts{0};
  std::size_t rows = 0;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    rows += kept_blocks(queries[q]);
    if ((one_query_tasks || rows >= kBatchRows) && q + 1 < queries.size()) {
      starts.push_back(q + 1);
      rows = 0;
    }
  }
  starts.push_back(queries.size());
  ScopedLibraryThreads single(1, 1);
  parallel_for_index(starts.size() - 1, threads, [&](std::size_t b) {
    match_range(queries, starts[b], starts[b + 1], refs, out + starts[b] * refs.size(), refs.size(),
                row_seconds ? row_seconds + starts[b] : nullptr, kernel);
    if (progress) progress->advance(starts[b + 1] - starts[b]);
  });
}

double match_flops(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs) {
  double ref_blocks = 0;
  for (const auto& r : refs)
    if (!is_blank(r)) ref_blocks += r.values.rows;
  double query_blocks = 0;
  for (const auto& q : queries) query_blocks += static_cast<double>(kept_blocks(q));
  const double depth = queries.empty() ? 0 : queries.front().values.cols;
  return 2.0 * query_blocks * ref_blocks * depth;
}

double match_flops_done(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs,
                        MatchKernel kernel) {
  if (queries.empty() || refs.empty()) return 0;
  if (!shared_cell_kernel_matches(queries, refs, kernel)) return match_flops(queries, refs);
  double pairs_q = 0, pairs_r = 0;
  for (const auto& q : queries) pairs_q += kept_blocks(q) > 0 ? 1 : 0;  // 0 for a blank query
  for (const auto& r : refs) pairs_r += is_blank(r) ? 0 : 1;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    if (is_blank(queries[q])) continue;  // a blank image carries no cells
    const ConstCellFactorsView v = cell_factors_view(queries[q].aux);
    return pairs_q * pairs_r * cell_match_flops_per_pair(v.cells_y, v.cells_x, v.bins);
  }
  return 0;
}

}  // namespace vprbench::cohog
