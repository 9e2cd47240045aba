#pragma once
#include <vector>

#include <opencv2/core.hpp>

namespace vprbench::cohog {

// CoHOG's regional HOG (the original's Hog_feature/hog.pyx), step by step:
//   img = sqrt(gray / max(gray)) * 255 in float64;
//   gx, gy = Sobel ksize 5 (float64); magnitude = |0.5 gx + 0.5 gy| (not Euclidean); angle = cv::phase
//   in degrees;
//   per cell x cell cell, each pixel votes m (1 - r/u) to bin floor(a/u) and m r/u to the next bin
//   (mod bins), with u = 360 / bins (integer), r = a mod u, magnitude and angle in float32 and the
//   arithmetic of the original's C (first vote in float64, second in float32, summed in float64);
//   blocks of 2 x 2 cells at a stride of one cell, each L2-normalised by a float32 norm (zero blocks stay
//   zero). Returns (n-1)^2 x 4*bins CV_32F, n = gray.rows / cell, blocks in row-major order.
// A blank image (max 0) gives NaN everywhere, as the original's 0/0 does.
// `factors`, where given, also receives the cell histograms and block norms the normalised blocks are made
// of (cell_matcher.h: the shared-cell matcher multiplies cells, not blocks).
cv::Mat regional_hog(const cv::Mat& gray_u8, int cell, int bins, cv::Mat* factors = nullptr);

// regional_hog's steps around its histograms, for a test that sums the histograms in another order:
// the input checks (one-line errors);
void check_regional_hog_input(const cv::Mat& gray_u8, int cell);
// the float64 gradient images (weighted = 0.5 gx + 0.5 gy before abs, angle in degrees); false for a blank image;
bool regional_hog_gradients(const cv::Mat& gray_u8, cv::Mat& weighted, cv::Mat& angle);
// the normalised 2 x 2-cell blocks (and the factors) from the cell histograms (cells_y x cells_x x bins).
cv::Mat regional_hog_blocks(const std::vector<double>& cells, int cells_y, int cells_x, int bins, cv::Mat* factors);

}  // namespace vprbench::cohog
