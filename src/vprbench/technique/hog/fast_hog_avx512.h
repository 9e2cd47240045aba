#pragma once
// FastHog's AVX-512 kernels (fast_hog_avx512.cc) and what they share with its scalar code and dispatch
// (fast_hog.cc): the per-thread work buffers and two constants. The kernels need AVX-512 F/BW/VBMI and FMA:
// they run only where avx512_supported() is true. Both files keep their file-local helpers in this namespace
// too, so those names must differ between them (a unity batch may hold both files).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "vprbench/technique/cv_fast_atan.h"
#include "vprbench/technique/hog/fast_hog.h"

namespace vprbench::fast_hog {

// cartToPolar's atan polynomial (technique/cv_fast_atan.h) is in degrees; OpenCV's HOG bins radians.
inline constexpr float kDegToRad = static_cast<float>(kCvPi / 180);
inline constexpr float kL2HysClip = 0.2f;  // L2Hys's threshold

// The per-thread work buffers: reused, since fresh large buffers for every image cost page faults.
struct Scratch {
  std::vector<float> g0, g1;             // per pixel of a row: the two votes
  std::vector<int> h0, h1;               // and their bins
  std::vector<float> onehot;             // AVX-512 path: per pixel, 16 lanes with both votes in their bins
  std::vector<std::uint8_t> split;       // AVX-512 path: 3 rows split into channels (split_row_avx512)
  std::vector<std::int32_t> perm;        // AVX-512 path, per pixel of 16 and first bin: the one-hot permute
  std::vector<std::uint16_t> perm_mask;  // and its lanes (h and h + 1 mod bins), each a __mmask16
  std::vector<float> row_cells;          // per (block column, cell column): the row's weighted votes
  std::vector<float> norm;               // a finished block row, value by value (l2hys_batch)
  std::vector<float> block_rows;         // ring of block rows being summed: (block column, cell x, cell y, lanes)
};

// Whether this machine has AVX-512 F/BW/VBMI and FMA.
bool avx512_supported();

// Sizes s.onehot for a row of `width` pixels and fills s.perm and s.perm_mask for `bins` (2 to 16) bins.
void prepare_onehot_avx512(int width, int bins, Scratch& s);

// One image row split into its three channels, each with a reflected pixel either side: planar[c][x + 1]
// is the row's pixel x; planar[c][0] and [width + 1] are pixels 1 and width - 2. Every plane has 64 bytes
// of slack after it, which the vector loops read (and this one writes) past the row.
void split_row_avx512(const std::uint8_t* row, int width, std::uint8_t* const planar[3]);

// Pixels [0, end) in groups of 16 (the last one partial; the arrays have 16 floats of slack): the channel
// choice (OpenCV's SIMD tie rule) and the votes (cartToPolar's fused vector atan): s.g0, s.g1 and the first
// bin s.h0. `up`, `mid` and `down` are split rows (split_row_avx512).
void row_avx512(std::uint8_t* const up[3], std::uint8_t* const mid[3], std::uint8_t* const down[3], int end,
                float angle_scale, int bins, Scratch& s);

// The one-hot vote vectors s.onehot of pixels [0, end) from their votes, one two-source permute each: lane h0
// takes g0 and lane h0 + 1 (mod bins) takes g1 of the pixel, from 16 pixels' g0 and g1 (bins >= 2).
void onehot_avx512(int end, int bins, Scratch& s);

// The default shape's row in one pass (one cell per block, the block 16 pixels, the stride 8), from the votes
// into s.row_cells; block bx's weight of its pixel j is taps[j] (j = 0 .. 15, all there). All pixels of the
// row are the vector code's.
void row_cells_default_shape_avx512(int width, int blocks, int bins, const FastHog::Tap* taps, Scratch& s);

// The row's weighted votes per (block column, cell column), from the one-hot vectors.
void row_cells_avx512(const float* onehot, int blocks, int cells, int stride, const FastHog::Tap* taps,
                      const int* tap_start, float* row_cells);

// rows[(slot, cy)] += w * row_cells[slot] for every slot of a block row.
void add_row_avx512(const float* row_cells, std::size_t slots, int cells, int cy, float w, float* rows);

// OpenCV's L2Hys of 16 blocks at once, as fast_hog.cc's l2hys_batch with count 16: e[k * stride + b] is value
// k of block b, n >= 4.
void l2hys_batch16_avx512(float* e, int n, std::size_t stride);

}  // namespace vprbench::fast_hog
