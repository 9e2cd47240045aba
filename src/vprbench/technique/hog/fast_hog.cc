// FastHog's scalar code and the dispatch between it and the AVX-512 kernels (fast_hog_avx512.cc).
#include "vprbench/technique/hog/fast_hog.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "vprbench/core/error.h"
#include "vprbench/technique/cv_fast_atan.h"
#include "vprbench/technique/hog/fast_hog_avx512.h"

namespace vprbench {
namespace fast_hog {
namespace {

// cartToPolar works in chunks of this many values and runs its vector loop (AVX2 dispatch: two 8-lane
// vectors a step) on a chunk of at least kVectorAtanMin values, its scalar code on shorter ones. Both are
// compiled with FMA, and fused differently: checked against cv::cartToPolar on random integer gradients.
constexpr int kAtanChunk = 1024;
constexpr int kVectorAtanMin = 16;

// Whether OpenCV's cartToPolar computes pixel x of a width-pixel row with its vector (fused) code.
bool fused_atan(int x, int width) {
  const int chunk_begin = x / kAtanChunk * kAtanChunk;
  return std::min(width - chunk_begin, kAtanChunk) >= kVectorAtanMin;
}

// One pixel's two votes from its gradient, as OpenCV's computeGradient (scalar form).
void votes_scalar(float dx, float dy, bool fused, float angle_scale, int bins, float& g0, float& g1, int& h0, int& h1) {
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
  float t = (a * kDegToRad) * angle_scale - 0.5f;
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
void row_scalar(const std::uint8_t* prev, const std::uint8_t* cur, const std::uint8_t* next, int width, int begin,
                int end, float angle_scale, int bins, Scratch& s) {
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
    votes_scalar(dx[best], dy[best], fused_atan(x, width), angle_scale, bins, s.g0[x], s.g1[x], s.h0[x], s.h1[x]);
  }
}

// One-hot vectors of the pixels [begin, end) that the scalar code did.
void onehot_scalar(int begin, int end, Scratch& s) {
  for (int x = begin; x < end; ++x) {
    float* v = s.onehot.data() + static_cast<std::size_t>(x) * 16;
    std::fill(v, v + 16, 0.f);
    v[s.h0[x]] += s.g0[x];
    v[s.h1[x]] += s.g1[x];
  }
}

void row_cells_scalar(const Scratch& s, int blocks, int cells, int stride, int lanes, const FastHog::Tap* taps,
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
// `count` <= kL2HysBatch blocks at once: e[k * stride + b] is value k of block b, and the same operations
// run in the same order for each block, so the loops over b vectorise without changing any result. n >= 4.
// OpenCV's 4-wide loop clips with minps (NaN gives the threshold), its tail with std::min.
constexpr int kL2HysBatch = 16;
void l2hys_batch(float* e, int n, std::size_t stride, int count) {
  float part[4][kL2HysBatch] = {}, sum[kL2HysBatch], scale[kL2HysBatch];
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
  for (auto& p : part) std::fill(p, p + kL2HysBatch, 0.f);
  for (int i = 0; i < groups; i += 4)
    for (int k = 0; k < 4; ++k) {
      float* v = e + (i + k) * stride;
      for (int b = 0; b < count; ++b) {
        const float x = v[b] * scale[b];
        v[b] = x < kL2HysClip ? x : kL2HysClip;
        part[k][b] += v[b] * v[b];
      }
    }
  for (int b = 0; b < count; ++b) sum[b] = (part[0][b] + part[1][b]) + (part[2][b] + part[3][b]);
  for (int i = groups; i < n; ++i) {
    float* v = e + i * stride;
    for (int b = 0; b < count; ++b) {
      v[b] = std::min(v[b] * scale[b], kL2HysClip);
      sum[b] += v[b] * v[b];
    }
  }
  for (int b = 0; b < count; ++b) scale[b] = 1.f / (std::sqrt(sum[b]) + 1e-3f);
  for (int i = 0; i < n; ++i) {
    float* v = e + i * stride;
    for (int b = 0; b < count; ++b) v[b] *= scale[b];
  }
}

}  // namespace
}  // namespace fast_hog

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

bool FastHog::vectorised() const { return bins_ >= 2 && bins_ <= 16 && fast_hog::avx512_supported(); }

std::size_t FastHog::dims() const { return static_cast<std::size_t>(blocks_) * blocks_ * cells_ * cells_ * bins_; }

void FastHog::compute(const cv::Mat& bgr, float* out, Path path) const {
  if (!supported_) throw Error("hog: this HOG shape is left to OpenCV (FastHog::supported() is false)");
  if (bgr.type() != CV_8UC3 || bgr.rows != size_ || bgr.cols != size_)
    throw Error("hog: FastHog needs an 8-bit BGR image of " + std::to_string(size_) + " x " + std::to_string(size_) +
                " pixels");
  using namespace fast_hog;
  thread_local Scratch s;
  const int width = size_;
  const bool vector = path == Path::kBest && vectorised();
  const std::size_t cells_per_block_row = static_cast<std::size_t>(blocks_) * cells_;
  const std::size_t padded = static_cast<std::size_t>(width) + 16;  // the vector code's slack
  s.g0.resize(padded);
  s.g1.resize(padded);
  s.h0.resize(padded);
  s.h1.resize(padded);
  if (vector) prepare_onehot_avx512(width, bins_, s);
  s.row_cells.resize(cells_per_block_row * lanes_);
  const int ring = (block_ + stride_ - 1) / stride_;  // block rows that can be open at once
  const std::size_t block_row_floats = cells_per_block_row * cells_ * lanes_;
  s.block_rows.resize(block_row_floats * ring);
  s.norm.resize(static_cast<std::size_t>(blocks_) * cells_ * cells_ * bins_);

  // The vector code does the pixels [0, vector_end): inside OpenCV's 4-pixel loop (its tie rule) and where
  // cartToPolar is vectorised; the scalar code the rest.
  int vector_end = width & ~3;
  if (width % kAtanChunk != 0 && width % kAtanChunk < kVectorAtanMin)
    vector_end = std::min(vector_end, width / kAtanChunk * kAtanChunk);
  if (width < kVectorAtanMin) vector_end = 0;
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
        split_row_avx512(bgr.data + step * split_next, width, split_rows(split_next).data());
      if (vector_end > 0)
        row_avx512(split_rows(y_up).data(), split_rows(y).data(), split_rows(y_down).data(), vector_end, angle_scale_,
                   bins_, s);
      row_scalar(prev, cur, next, width, vector_end, width, angle_scale_, bins_, s);
      if (fused) {
        row_cells_default_shape_avx512(width, blocks_, bins_, x_taps_.data(), s);
      } else {
        onehot_avx512(vector_end, bins_, s);
        onehot_scalar(vector_end, width, s);
        row_cells_avx512(s.onehot.data(), blocks_, cells_, stride_, x_taps_.data(), x_tap_start_.data(),
                         s.row_cells.data());
      }
    } else {
      row_scalar(prev, cur, next, width, 0, width, angle_scale_, bins_, s);
      row_cells_scalar(s, blocks_, cells_, stride_, lanes_, x_taps_.data(), x_tap_start_.data(), s.row_cells.data());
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
          add_row_avx512(s.row_cells.data(), cells_per_block_row, cells_, cy, w, rows);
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
      for (int bx = 0; bx < blocks_; bx += kL2HysBatch)
        if (vector && bx + kL2HysBatch <= blocks_)
          l2hys_batch16_avx512(s.norm.data() + bx, hist, blocks_);
        else
          l2hys_batch(s.norm.data() + bx, hist, blocks_, std::min(kL2HysBatch, blocks_ - bx));
      for (int bx = 0; bx < blocks_; ++bx) {
        float* dst = out + static_cast<std::size_t>(bx * blocks_ + by) * hist;
        for (int k = 0; k < hist; ++k) dst[k] = s.norm[static_cast<std::size_t>(k) * blocks_ + bx];
      }
    }
  }
}

}  // namespace vprbench