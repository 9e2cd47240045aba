#include "vprbench/technique/densevlad/flat_dense_sift.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace vprbench::densevlad {
namespace {

// The loops below are written for the vectoriser (fixed trip counts, no aliasing, selects instead of
// branches); the build has no -march, so each hot function is also compiled for AVX2+FMA and AVX-512 and
// picked at load time.
#define VPRBENCH_FLAT_SIFT_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))

constexpr int kFlatSiftOrientations = 8;
constexpr float kFlatSiftPi = 3.14159265358979323846f;

// Square roots vectorise only without errno: this file alone is compiled with -fno-math-errno
// (CMakeLists.txt), and nothing here reads errno.

// One image row's gradients split over the 8 orientation bins, interleaved: out[x * 8 + o]. Central
// differences (one-sided at the border) as vl_dsift; the angle is vlfeat's fast atan2 approximation
// (documented in vl/mathop.h: r = (x -+ |y|) / (x +- |y|), angle = pi/4 or 3pi/4 + (0.1821 r^2 - 0.9675) r),
// which vl_dsift uses and whose error (~1e-3 rad) is larger than our tolerance, so it is reproduced.
VPRBENCH_FLAT_SIFT_CLONES void flat_sift_gradient_row(const float* __restrict up, const float* __restrict mid,
                                                      const float* __restrict down, float dy_scale, int width,
                                                      float* __restrict gx, float* __restrict out) {
  gx[0] = mid[1] - mid[0];
  gx[width - 1] = mid[width - 1] - mid[width - 2];
  for (int x = 1; x < width - 1; ++x) gx[x] = 0.5f * (mid[x + 1] - mid[x - 1]);
  for (int x = 0; x < width; ++x) {
    const float dx = gx[x];
    const float dy = dy_scale * (down[x] - up[x]);
    const float abs_y = std::fabs(dy) + FLT_EPSILON;
    const bool right = dx >= 0;
    const float r = right ? (dx - abs_y) / (dx + abs_y) : (dx + abs_y) / (abs_y - dx);
    const float base = right ? kFlatSiftPi / 4 : 3 * kFlatSiftPi / 4;
    float angle = base + (0.1821f * r * r - 0.9675f) * r;
    angle = dy < 0 ? -angle : angle;
    angle = angle < 0 ? angle + 2 * kFlatSiftPi : angle;  // [0, 2 pi]
    const float squared = dx * dx + dy * dy;
    // vlfeat's fast square root returns 0 below 1e-8.
    const float magnitude = squared < 1e-8f ? 0.0f : std::sqrt(squared);
    const float nt = angle * (kFlatSiftOrientations / (2 * kFlatSiftPi));  // [0, 8]
    // Linear split between the two nearest bins, circularly: weight max(0, 1 - circular |nt - o|).
    for (int o = 0; o < kFlatSiftOrientations; ++o) {
      float d = nt - static_cast<float>(o);
      d = d > 4.0f ? d - 8.0f : d;
      d = d < -4.0f ? d + 8.0f : d;
      const float hat = 1.0f - std::fabs(d);  // max(0, 1 - |d|)
      out[x * kFlatSiftOrientations + o] = hat > 0.0f ? magnitude * hat : 0.0f;
    }
  }
}

// acc[i] = sum_t kernel[t] rows[t][i]: the vertical triangular filter of one output row.
VPRBENCH_FLAT_SIFT_CLONES void flat_sift_vertical(const float* const* rows, const float* kernel, int taps, int n,
                                                  float* __restrict acc) {
  for (int i = 0; i < n; ++i) acc[i] = 0;
  for (int t = 0; t < taps; ++t) {
    const float* __restrict row = rows[t];
    const float k = kernel[t];
    for (int i = 0; i < n; ++i) acc[i] += k * row[i];
  }
}

// out[i] = sum_u kernel[u] padded[i + 8 u]: the horizontal triangular filter of one interleaved row.
VPRBENCH_FLAT_SIFT_CLONES void flat_sift_horizontal(const float* __restrict padded, const float* kernel, int taps,
                                                    int n, float* __restrict out) {
  for (int i = 0; i < n; ++i) out[i] = 0;
  for (int u = 0; u < taps; ++u) {
    const float k = kernel[u];
    const float* __restrict src = padded + u * kFlatSiftOrientations;
    for (int i = 0; i < n; ++i) out[i] += k * src[i];
  }
}

// 16 floats as one GCC vector (four SSE, two AVX or one AVX-512 register, whichever the clone has): sums
// in it, then a shuffle tree, keep the reductions in registers (4 dependent adds instead of 15 through
// the stack). The helpers take references, never vectors by value, so no ABI differs between clones.
typedef float FlatSiftLanes __attribute__((vector_size(64)));
typedef float FlatSiftHalf __attribute__((vector_size(32)));
typedef float FlatSiftQuarter __attribute__((vector_size(16)));

__attribute__((always_inline)) inline void flat_sift_load(FlatSiftLanes& v, const float* p) {
  __builtin_memcpy(&v, p, sizeof(v));
}

__attribute__((always_inline)) inline void flat_sift_store(float* p, const FlatSiftLanes& v) {
  __builtin_memcpy(p, &v, sizeof(v));
}

__attribute__((always_inline)) inline float flat_sift_sum(const FlatSiftLanes& v) {
  const FlatSiftHalf h = __builtin_shufflevector(v, v, 0, 1, 2, 3, 4, 5, 6, 7) +
                         __builtin_shufflevector(v, v, 8, 9, 10, 11, 12, 13, 14, 15);
  const FlatSiftQuarter q = __builtin_shufflevector(h, h, 0, 1, 2, 3) + __builtin_shufflevector(h, h, 4, 5, 6, 7);
  return (q[0] + q[2]) + (q[1] + q[3]);
}

// vl_dsift's normalisation of one gathered descriptor: the mass over the frame area (its `norm`), then
// L2 (+FLT_EPSILON), clamp at 0.2, L2 again.
VPRBENCH_FLAT_SIFT_CLONES float flat_sift_normalize(float* __restrict d, float area) {
  constexpr int kLanes = 16;
  FlatSiftLanes mass = {}, squares = {};
  for (int i = 0; i < FlatDenseSift::kDims; i += kLanes) {
    FlatSiftLanes v;
    flat_sift_load(v, d + i);
    mass += v;
    squares += v * v;
  }
  const float first = 1.0f / (std::sqrt(flat_sift_sum(squares)) + FLT_EPSILON);
  const FlatSiftLanes cap = {0.2f, 0.2f, 0.2f, 0.2f, 0.2f, 0.2f, 0.2f, 0.2f,
                             0.2f, 0.2f, 0.2f, 0.2f, 0.2f, 0.2f, 0.2f, 0.2f};
  FlatSiftLanes clamped = {};
  for (int i = 0; i < FlatDenseSift::kDims; i += kLanes) {
    FlatSiftLanes v;
    flat_sift_load(v, d + i);
    v *= first;
    v = v < cap ? v : cap;
    clamped += v * v;
    flat_sift_store(d + i, v);
  }
  const float second = 1.0f / (std::sqrt(flat_sift_sum(clamped)) + FLT_EPSILON);
  for (int i = 0; i < FlatDenseSift::kDims; i += kLanes) {
    FlatSiftLanes v;
    flat_sift_load(v, d + i);
    v *= second;
    flat_sift_store(d + i, v);
  }
  return flat_sift_sum(mass) / area;
}

// vl_dsift's flat-window bin weight: the mean of the Gaussian window (sigma = window_size bins, centred on
// the descriptor) over the 2 bin_size - 1 pixels of the spatial bin's triangular support.
float flat_sift_window_mean(int bin_size, int bin, double window_size) {
  const double delta = bin_size * (bin - 0.5 * 3);
  const double sigma = bin_size * window_size;
  double sum = 0;
  for (int x = -bin_size + 1; x <= bin_size - 1; ++x) {
    const double z = (x - delta) / sigma;
    sum += std::exp(-0.5 * z * z);
  }
  return static_cast<float>(sum / (2 * bin_size - 1));
}

}  // namespace

VPRBENCH_FLAT_SIFT_CLONES void root_sift_128(float* __restrict d) {
  constexpr int kLanes = 16;
  FlatSiftLanes lanes = {};
  for (int i = 0; i < FlatDenseSift::kDims; i += kLanes) {
    FlatSiftLanes v;
    flat_sift_load(v, d + i);
    lanes += v;
  }
  const float l1 = flat_sift_sum(lanes);
  if (l1 <= 0) return;
  const float inverse = 1.0f / l1;
  for (int i = 0; i < FlatDenseSift::kDims; ++i) d[i] = std::sqrt(d[i] * inverse);
}

void FlatDenseSift::compute(const float* image, int width, int height, int bin_size, int step, int offset,
                            double window_size) {
  width_ = width;
  height_ = height;
  bin_size_ = bin_size;
  step_ = step;
  offset_ = offset;
  const int extent = 3 * bin_size;  // between the outer bin centres
  frames_x_ = width - 1 - offset - extent >= 0 ? (width - 1 - offset - extent) / step + 1 : 0;
  frames_y_ = height - 1 - offset - extent >= 0 ? (height - 1 - offset - extent) / step + 1 : 0;
  for (int by = 0; by < 4; ++by)
    for (int bx = 0; bx < 4; ++bx)
      bin_weight_[by][bx] =
          flat_sift_window_mean(bin_size, by, window_size) * flat_sift_window_mean(bin_size, bx, window_size);
  if (frames() == 0 || width < 2 || height < 2) {
    frames_x_ = frames_y_ = 0;
    return;
  }

  // Which image rows some frame samples (a bin centre row), and their slots.
  row_slot_.assign(height, -1);
  int slots = 0;
  for (int fy = 0; fy < frames_y_; ++fy)
    for (int by = 0; by < 4; ++by) row_slot_[offset + fy * step + by * bin_size] = 0;
  for (int y = 0; y < height; ++y)
    if (row_slot_[y] == 0) row_slot_[y] = slots++;

  // The triangular kernel of unit height, (b - |t|) / b for |t| < b; its product over y and x is vlfeat's
  // unit-integral kernel times the b^2 that vl_dsift multiplies back.
  const int taps = 2 * bin_size - 1;
  const int pad = bin_size - 1;
  float kernel[2 * 64 - 1];
  for (int t = 0; t < taps; ++t)
    kernel[t] = static_cast<float>(bin_size - std::abs(t - pad)) / static_cast<float>(bin_size);

  const std::size_t row_floats = static_cast<std::size_t>(width) * kFlatSiftOrientations;
  ring_.resize(row_floats * taps);
  ring_row_.assign(taps, -1);
  vertical_.resize(row_floats);
  padded_.resize(static_cast<std::size_t>(width + 2 * pad) * kFlatSiftOrientations);
  gx_.resize(width);
  filtered_.resize(row_floats * slots);
  // Orientation planes of image row y, computed once into the ring (a filtered row reads 2b - 1 of them,
  // which all lie in the window of the last 2b - 1 rows).
  const auto plane_row = [&](int y) -> const float* {
    float* slot = ring_.data() + row_floats * (y % taps);
    if (ring_row_[y % taps] != y) {
      const float* mid = image + static_cast<std::size_t>(y) * width;
      const float* up = y == 0 ? mid : mid - width;
      const float* down = y == height - 1 ? mid : mid + width;
      const float dy_scale = (y == 0 || y == height - 1) ? 1.0f : 0.5f;
      flat_sift_gradient_row(up, mid, down, dy_scale, width, gx_.data(), slot);
      ring_row_[y % taps] = y;
    }
    return slot;
  };

  // Triangular filters, y then x, border replicated, only on the rows that frames sample (in increasing
  // order, so the ring always holds the window).
  const float* rows[2 * 64 - 1];
  for (int y = 0; y < height; ++y) {
    if (row_slot_[y] < 0) continue;
    for (int t = 0; t < taps; ++t) rows[t] = plane_row(std::clamp(y + t - pad, 0, height - 1));
    flat_sift_vertical(rows, kernel, taps, static_cast<int>(row_floats), vertical_.data());
    for (int x = -pad; x < width + pad; ++x) {
      const float* src =
          vertical_.data() + static_cast<std::size_t>(std::clamp(x, 0, width - 1)) * kFlatSiftOrientations;
      std::copy(src, src + kFlatSiftOrientations,
                padded_.data() + static_cast<std::size_t>(x + pad) * kFlatSiftOrientations);
    }
    flat_sift_horizontal(padded_.data(), kernel, taps, static_cast<int>(row_floats),
                         filtered_.data() + row_floats * row_slot_[y]);
  }
}

void FlatDenseSift::row(int row, float* out, float* norms) const {
  const std::size_t row_floats = static_cast<std::size_t>(width_) * kFlatSiftOrientations;
  const float area = static_cast<float>((3 * bin_size_ + 1) * (3 * bin_size_ + 1));
  const int fy = offset_ + row * step_;
  for (int i = 0; i < frames_x_; ++i) {
    const int fx = offset_ + i * step_;
    float* d = out + static_cast<std::size_t>(i) * kDims;
    for (int by = 0; by < 4; ++by) {
      const float* src = filtered_.data() + row_floats * row_slot_[fy + by * bin_size_];
      for (int bx = 0; bx < 4; ++bx) {
        const float w = bin_weight_[by][bx];
        const float* bin = src + static_cast<std::size_t>(fx + bx * bin_size_) * kFlatSiftOrientations;
        float* dst = d + (by * 4 + bx) * kFlatSiftOrientations;
        for (int o = 0; o < kFlatSiftOrientations; ++o) dst[o] = w * bin[o];
      }
    }
    norms[i] = flat_sift_normalize(d, area);
  }
}

}  // namespace vprbench::densevlad
