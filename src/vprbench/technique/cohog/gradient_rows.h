#pragma once
#include <functional>

#include <opencv2/core.hpp>

namespace vprbench::cohog {

// CoHOG's gradient step without the four whole-image float64 arrays OpenCV would make, row by row, with the
// same bits as
//     cv::Sobel(img, gx, CV_64F, 1, 0, 5); cv::Sobel(img, gy, CV_64F, 0, 1, 5);
//     weighted = cv::addWeighted(gx, 0.5, gy, 0.5, 0); angle = cv::phase(gx, gy, true)
// on OpenCV 4.6 as Debian builds it (its AVX2 dispatch, which contracts multiply-adds): the Sobel kernels as its
// separable float64 filter applies them (the row filter k0 x0 then fused multiply-adds in kernel order; the
// column filter on the symmetric or antisymmetric pairs of rows; reflect-101 borders), and the angle as
// cv::phase's float64 path computes it (the values converted to float and its vectorised float atan). Tested
// bit for bit against those calls (regional_hog_test.cc).
//
// img is the 8-bit grey image through a table, img = table[gray] (CoHOG's sqrt(gray / max) * 255), looked up row
// by row as the filters read it. Calls per_row(y, weighted, angle) for y = 0 .. rows - 1 in order; the arrays
// hold gray.cols values and are valid during the call. gray: CV_8UC1, at least 3 x 3. Needs AVX-512F
// (gradient_rows_available()).
bool gradient_rows_available();
void gradient_rows(const cv::Mat& gray_u8, const double (&table)[256], int rows,
                   const std::function<void(int y, const double* weighted, const double* angle)>& per_row);

}  // namespace vprbench::cohog
