#pragma once
#include <opencv2/core.hpp>

namespace vprbench::cnn {

// RegionVLAD's regions of interest (Khaliq et al. 2019, as the original code computes them): on each
// channel of a C x H x W map, the connected regions (8-connected) of equal integer-truncated value,
// value 0 being background; each region's energy is the mean of its (untruncated) activations. The `count`
// most energetic regions over all channels are kept, and each is described by the sum of the C-d local
// features over its bounding box. Returns count x C float32 (rows past the number of regions are zero).
// As in the original, a region whose energy equals an earlier region's takes that earlier region's box.
cv::Mat regionvlad_rois(const cv::Mat& features, int count);

// VLAD of the ROIs over a vocabulary (K x C centers): each ROI goes to its nearest center (Euclidean), the
// residuals are summed per center, then signed square root and L2 over the whole K x C. Returns 1 x (K C).
cv::Mat regionvlad_vlad(const cv::Mat& rois, const cv::Mat& centers);

}  // namespace vprbench::cnn
