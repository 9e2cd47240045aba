#include "vprbench/technique/cohog/entropy_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <immintrin.h>

#include "vprbench/core/error.h"

namespace vprbench::cohog {

RankEntropy::RankEntropy(int radius) : radius_(radius) {
  if (radius < 0 || radius > 50)
    throw Error("cohog: entropy disk radius must be between 0 and 50, got " + std::to_string(radius));
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx)
      if (dx * dx + dy * dy <= radius * radius) offsets_.emplace_back(dx, dy);
  population_max_ = static_cast<int>(offsets_.size());
  // Half-widths of the disk per row offset: moving one column right removes the left end of each footprint row
  // and adds the right end (a sliding histogram, as skimage's own core does).
  half_width_.assign(static_cast<std::size_t>(2 * radius + 1), -1);
  for (const auto& o : offsets_) {
    int& w = half_width_[static_cast<std::size_t>(o.y + radius)];
    w = std::max(w, o.x);
  }
  const int stride = population_max_ + 1;
  term_.assign(static_cast<std::size_t>(stride * stride), 0.0);
  for (int pop = 1; pop <= population_max_; ++pop)
    for (int count = 1; count <= pop; ++count) {
      const double p = static_cast<double>(count) / static_cast<double>(pop);
      term_[static_cast<std::size_t>(count * stride + pop)] = p * std::log(p) / 0.6931471805599453;
    }
}

cv::Mat RankEntropy::apply(const cv::Mat& gray_u8) const {
  if (gray_u8.type() != CV_8UC1) throw Error("cohog: the entropy filter needs an 8-bit single-channel image");
  cv::Mat out(gray_u8.rows, gray_u8.cols, CV_64F);
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  if (avx512)
    apply_rows_avx512(gray_u8, out);
  else
    apply_rows_scalar(gray_u8, out);
  return out;
}

cv::Mat RankEntropy::apply_one_row_at_a_time(const cv::Mat& gray_u8) const {
  if (gray_u8.type() != CV_8UC1) throw Error("cohog: the entropy filter needs an 8-bit single-channel image");
  cv::Mat out(gray_u8.rows, gray_u8.cols, CV_64F);
  apply_rows_scalar(gray_u8, out);
  return out;
}

void RankEntropy::apply_rows_scalar(const cv::Mat& gray_u8, cv::Mat& out) const {
  const int rows = gray_u8.rows, cols = gray_u8.cols;
  const int stride = population_max_ + 1;
  int counts[256];
  std::uint64_t present[4];  // which grey levels occur, to visit them in ascending order
  int pop = 0;
  auto add = [&](int rr, int cc) {
    if (rr < 0 || rr >= rows || cc < 0 || cc >= cols) return;
    const int v = gray_u8.at<std::uint8_t>(rr, cc);
    if (counts[v]++ == 0) present[v >> 6] |= std::uint64_t{1} << (v & 63);
    ++pop;
  };
  auto remove = [&](int rr, int cc) {
    if (rr < 0 || rr >= rows || cc < 0 || cc >= cols) return;
    const int v = gray_u8.at<std::uint8_t>(rr, cc);
    if (--counts[v] == 0) present[v >> 6] &= ~(std::uint64_t{1} << (v & 63));
    --pop;
  };
  for (int r = 0; r < rows; ++r) {
    std::fill(std::begin(counts), std::end(counts), 0);
    std::fill(std::begin(present), std::end(present), 0);
    pop = 0;
    for (const auto& o : offsets_) add(r + o.y, o.x);
    for (int c = 0; c < cols; ++c) {
      if (c > 0)
        for (int dy = -radius_; dy <= radius_; ++dy) {
          const int w = half_width_[static_cast<std::size_t>(dy + radius_)];
          remove(r + dy, c - 1 - w);
          add(r + dy, c + w);
        }
      double e = 0.;
      for (int word = 0; word < 4; ++word)
        for (std::uint64_t bits = present[word]; bits; bits &= bits - 1) {
          const int v = word * 64 + __builtin_ctzll(bits);
          e -= term_[static_cast<std::size_t>(counts[v] * stride + pop)];
        }
      out.at<double>(r, c) = pop ? e : 0.0;
    }
  }
}

// Eight rows at once, one per lane: each lane's histogram slides along its row as above, and each column's
// entropies are summed over the grey levels present in any of the eight, in ascending order. A level absent
// from a lane gives that lane term_[0 * stride + pop] = +0, and e - 0 is e exactly, so every lane subtracts the
// same terms in the same order as the scalar loop: the same bits. The eight dependent chains of subtractions
// then run side by side instead of one after the other.
__attribute__((target("avx512f"))) void RankEntropy::apply_rows_avx512(const cv::Mat& gray_u8, cv::Mat& out) const {
  constexpr int kLanes = 8;
  const int rows = gray_u8.rows, cols = gray_u8.cols;
  const int stride = population_max_ + 1;
  alignas(64) std::int32_t counts[256][kLanes];  // counts[level][lane]
  alignas(64) std::int32_t pop[kLanes];
  int total[256];            // over the lanes, to know which levels any lane holds
  std::uint64_t present[4];  // levels with total > 0
  const auto add = [&](int lane, int rr, int cc) {
    if (rr < 0 || rr >= rows || cc < 0 || cc >= cols) return;
    const int v = gray_u8.ptr<std::uint8_t>(rr)[cc];
    ++counts[v][lane];
    if (total[v]++ == 0) present[v >> 6] |= std::uint64_t{1} << (v & 63);
    ++pop[lane];
  };
  const auto remove = [&](int lane, int rr, int cc) {
    if (rr < 0 || rr >= rows || cc < 0 || cc >= cols) return;
    const int v = gray_u8.ptr<std::uint8_t>(rr)[cc];
    --counts[v][lane];
    if (--total[v] == 0) present[v >> 6] &= ~(std::uint64_t{1} << (v & 63));
    --pop[lane];
  };
  const __m256i stride_v = _mm256_set1_epi32(stride);
  const __m512d zero = _mm512_setzero_pd();
  for (int r0 = 0; r0 < rows; r0 += kLanes) {
    const int lanes = std::min(kLanes, rows - r0);  // lanes past the last row stay empty: pop 0, terms 0
    std::memset(counts, 0, sizeof counts);
    std::memset(pop, 0, sizeof pop);
    std::fill(std::begin(total), std::end(total), 0);
    std::fill(std::begin(present), std::end(present), 0);
    for (int lane = 0; lane < lanes; ++lane)
      for (const auto& o : offsets_) add(lane, r0 + lane + o.y, o.x);
    for (int c = 0; c < cols; ++c) {
      if (c > 0)
        for (int lane = 0; lane < lanes; ++lane)
          for (int dy = -radius_; dy <= radius_; ++dy) {
            const int w = half_width_[static_cast<std::size_t>(dy + radius_)];
            remove(lane, r0 + lane + dy, c - 1 - w);
            add(lane, r0 + lane + dy, c + w);
          }
      const __m256i pop_v = _mm256_load_si256(reinterpret_cast<const __m256i*>(pop));
      __m512d e = _mm512_setzero_pd();
      for (int word = 0; word < 4; ++word)
        for (std::uint64_t bits = present[word]; bits; bits &= bits - 1) {
          const int v = word * 64 + __builtin_ctzll(bits);
          const __m256i count = _mm256_load_si256(reinterpret_cast<const __m256i*>(counts[v]));
          const __m256i index = _mm256_add_epi32(_mm256_mullo_epi32(count, stride_v), pop_v);
          // Masked form: GCC 12 warns on the plain gather (its undefined pass-through).
          e = _mm512_sub_pd(e, _mm512_mask_i32gather_pd(zero, 0xFF, index, term_.data(), 8));
        }
      alignas(64) double lane_e[kLanes];
      _mm512_store_pd(lane_e, e);
      for (int lane = 0; lane < lanes; ++lane) out.at<double>(r0 + lane, c) = pop[lane] ? lane_e[lane] : 0.0;
    }
  }
}

namespace {

// numpy's pairwise_sum for float64 (numpy/core/src/umath/loops_utils.h): plain loop below 8 values, 8
// interleaved partial sums up to 128, recursive halves above.
double numpy_pairwise_sum(const double* a, int n) {
  if (n < 8) {
    double res = 0.;
    for (int i = 0; i < n; ++i) res += a[i];
    return res;
  }
  if (n <= 128) {
    double r[8];
    for (int k = 0; k < 8; ++k) r[k] = a[k];
    int i = 8;
    for (; i < n - (n % 8); i += 8)
      for (int k = 0; k < 8; ++k) r[k] += a[i + k];
    double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) res += a[i];
    return res;
  }
  int n2 = n / 2;
  n2 -= n2 % 8;
  return numpy_pairwise_sum(a, n2) + numpy_pairwise_sum(a + n2, n - n2);
}

// numpy_pairwise_sum over a window read in place, element i of the flattened window being
// (row + i / width, col + i % width). With width a multiple of 8, every run of 8 values the 8 partial sums take
// starts at a multiple of 8 (the halves are cut at multiples of 8) and so lies within one image row: the
// same additions in the same order as on a copy, without the copy.
struct EntropyWindow {
  const cv::Mat* image;
  int row, col, width;
  const double* at(int i) const { return image->ptr<double>(row + i / width) + col + i % width; }
};

double numpy_pairwise_sum_window(const EntropyWindow& w, int begin, int n) {
  if (n < 8) {
    double res = 0.;
    for (int i = 0; i < n; ++i) res += *w.at(begin + i);
    return res;
  }
  if (n <= 128) {
    // Walk the window 8 values at a time without a division per step: (row, col) of element begin + i.
    int row = begin / w.width, col = begin % w.width;
    const auto next8 = [&]() {
      const double* p = w.image->ptr<double>(w.row + row) + w.col + col;
      col += 8;
      if (col == w.width) col = 0, ++row;
      return p;
    };
    double r[8];
    const double* first = next8();
    for (int k = 0; k < 8; ++k) r[k] = first[k];
    int i = 8;
    for (; i < n - (n % 8); i += 8) {
      const double* p = next8();
      for (int k = 0; k < 8; ++k) r[k] += p[k];
    }
    double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) res += *w.at(begin + i);
    return res;
  }
  int n2 = n / 2;
  n2 -= n2 % 8;
  return numpy_pairwise_sum_window(w, begin, n2) + numpy_pairwise_sum_window(w, begin + n2, n - n2);
}

}  // namespace

double numpy_window_sum(const cv::Mat& image_f64, int row, int col, int height, int width) {
  // numpy's reduction iterator copies a non-contiguous window into its buffer (8192 items) and runs the
  // pairwise sum over each buffer-full of the flattened window, adding the pieces in order.
  constexpr std::size_t kNumpyBufferSize = 8192;
  if (width % 8 == 0 && static_cast<std::size_t>(height) * static_cast<std::size_t>(width) <= kNumpyBufferSize)
    return numpy_pairwise_sum_window(EntropyWindow{&image_f64, row, col, width}, 0, height * width);
  std::vector<double> flat;
  flat.reserve(static_cast<std::size_t>(height) * static_cast<std::size_t>(width));
  for (int r = row; r < row + height; ++r) {
    const double* p = image_f64.ptr<double>(r) + col;
    flat.insert(flat.end(), p, p + width);
  }
  double total = 0.;
  for (std::size_t begin = 0; begin < flat.size(); begin += kNumpyBufferSize) {
    const std::size_t n = std::min(kNumpyBufferSize, flat.size() - begin);
    total += numpy_pairwise_sum(flat.data() + begin, static_cast<int>(n));
  }
  return total;
}

cv::Mat region_goodness(const cv::Mat& entropy_full, int cell, int blocks_per_side, double threshold) {
  cv::Mat goodness(1, blocks_per_side * blocks_per_side, CV_32F);
  // The original divides by 8 * (cell * 4 * cell): 8 bits, times the 2x2-cell window's pixel count.
  const double denominator = 8.0 * (cell * 4 * cell);
  for (int a = 0; a < blocks_per_side; ++a)
    for (int b = 0; b < blocks_per_side; ++b) {
      // numpy slicing clips a window that runs past the image; only possible if size is not a
      // multiple of cell, where the last window is cut.
      const int h = std::min(2 * cell, entropy_full.rows - a * cell);
      const int w = std::min(2 * cell, entropy_full.cols - b * cell);
      const double local = numpy_window_sum(entropy_full, a * cell, b * cell, h, w) / denominator;
      goodness.at<float>(0, a * blocks_per_side + b) = local >= threshold ? 1.0f : 0.0f;
    }
  return goodness;
}

}  // namespace vprbench::cohog
