#pragma once
#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

namespace vprbench::cohog {

// The shared-cell CoHOG matcher: the same scores as the block matcher (matcher.h) with about 2.7x fewer
// FLOPs. A block is 2 x 2 cells divided by its norm, so
//     <q_i, r_j> = (c_q(a) . c_r(b) + c_q(a+1) . c_r(b+1) + c_q(a+W) . c_r(b+W) + c_q(a+W+1) . c_r(b+W+1))
//                  / (|q_i| |r_j|)
// over the blocks' top-left cells a, b on a grid W cells wide. Each cell-cell product E(a, b) is shared by up
// to four block pairs: E is computed once per pair of cell rows along each diagonal (ref row - query row =
// const), two consecutive rows summed give the vertical pairs F, and a one-lane shift of F gives the
// horizontal pairs, then the scale by the ref block's 1/norm and the running max over ref blocks. The
// query's 1/norm is applied after the max (it is positive, and rounding is monotone). Per pair of images
// that is 2 x bins x 32 x W FLOPs per cell-row pair, (H - 1)^2 + 2H - 3 of them, plus 4 x 32 per block
// pair for the sums, scale and max, instead of 2 x 4 bins per block pair (cell_match_flops).
// Differences from the block matcher are float32 rounding only (~1e-7 relative: all the values are
// non-negative histogram sums, so no cancellation).

// An image's factors (Descriptor::aux of a CoHOG descriptor): one 1 x N CV_32F row holding
// [cells_y, cells_x, bins, cells (cells_y x cells_x x bins, row-major), 1/norm per block ((cells_y-1) x
// (cells_x-1); 0 for a zero block)].
cv::Mat make_cell_factors(int cells_y, int cells_x, int bins);
struct CellFactorsView {
  int cells_y = 0, cells_x = 0, bins = 0;
  float* cells = nullptr;
  float* inv_norms = nullptr;
};
CellFactorsView cell_factors_view(cv::Mat& factors);
struct ConstCellFactorsView {
  int cells_y = 0, cells_x = 0, bins = 0;
  const float* cells = nullptr;
  const float* inv_norms = nullptr;
};
// Empty view (cells_y == 0) when `factors` is empty or malformed.
ConstCellFactorsView cell_factors_view(const cv::Mat& factors);

// Whether the shared-cell kernel can match these factors (AVX-512F, grid at most 32 cells wide).
bool cell_kernel_available(const ConstCellFactorsView& f);

// A query prepared once for many refs: its cells transposed (per cell row and bin, 32 lanes of cells).
class CellQuery {
 public:
  explicit CellQuery(const ConstCellFactorsView& query);
  // best[i] = max over the ref's blocks j of <q_i, r_j>, for every query block i (row-major), into
  // best[0 .. (cells_y-1)(cells_x-1)). The ref must have the query's grid and bins.
  void max_dots(const ConstCellFactorsView& ref, float* best) const;

 private:
  ConstCellFactorsView query_;
  std::vector<float> transposed_;
  mutable std::vector<float> work_;
};

// The same in float64 (the factors of a float64 descriptor: CohogTechnique::to_float64 converts them), for the
// float64 t_m row: the original matches in float64.
struct ConstCellFactorsView64 {
  int cells_y = 0, cells_x = 0, bins = 0;
  const double* cells = nullptr;
  const double* inv_norms = nullptr;
};
ConstCellFactorsView64 cell_factors_view64(const cv::Mat& factors);  // empty view unless CV_64F and well formed
bool cell_kernel_available(const ConstCellFactorsView64& f);
class CellQuery64 {
 public:
  explicit CellQuery64(const ConstCellFactorsView64& query);
  void max_dots(const ConstCellFactorsView64& ref, double* best) const;

 private:
  ConstCellFactorsView64 query_;
  std::vector<double> transposed_;
  mutable std::vector<double> work_;
};

// FLOPs the shared-cell kernel performs for one (query, ref) pair, padded lanes included.
double cell_match_flops_per_pair(int cells_y, int cells_x, int bins);

}  // namespace vprbench::cohog
