#pragma once
#include <string>

#include <opencv2/core.hpp>

namespace vprbench::cnn {

// How a feature map (1 x C x H x W, or a flat 1 x D output) becomes one row vector.
struct Pooling {
  enum class Kind { kFlatten, kAverage, kMax, kGem, kRmac, kSpp, kNetVlad };
  Kind kind = Kind::kFlatten;
  double p = 3.0;       // GeM exponent
  int rmac_levels = 3;  // R-MAC scales
  // NetVLAD: centroids K x C, and the soft-assignment 1x1 convolution (K x C weights, K biases).
  cv::Mat centroids, assign_weights, assign_bias;

  std::string name() const;
  // Returns 1 x D float32. Throws vprbench::Error when the map does not fit (e.g. netvlad with the wrong C).
  cv::Mat apply(const cv::Mat& features) const;
};

// Parses `flatten`, `gap` / `spoc` / `avg`, `mac` / `max`, `gem` / `gem:p=3`, `rmac`, `spp`, `netvlad`
// (the cluster file is given separately). Throws vprbench::Error naming `technique`.
Pooling parse_pooling(const std::string& text, const std::string& technique);

// A view of a 1 x C x H x W (or C x H x W) blob as C rows of H*W values; `h`, `w` receive the map size.
cv::Mat channels_by_positions(const cv::Mat& features, int& h, int& w);

// The poolings on a C x (H*W) view, exposed for the named techniques and their tests.
cv::Mat pool_average(const cv::Mat& cxn);
cv::Mat pool_max(const cv::Mat& cxn);
cv::Mat pool_gem(const cv::Mat& cxn, double p);
cv::Mat pool_rmac(const cv::Mat& cxn, int h, int w, int levels);
// AMOSNet/HybridNet's spatial pyramid: per channel the max over 1 + 4 + 9 + 16 = 30 regions, laid out
// channel-major (C x 30, as the original's features[i, region]). On a 13 x 13 map the regions are the
// original's slices, which skip some rows and columns (level 2: 0:6 and 7:12, ...); on other sizes the
// map is split evenly.
cv::Mat pool_spp(const cv::Mat& cxn, int h, int w);
cv::Mat pool_netvlad(const cv::Mat& cxn, const cv::Mat& centroids, const cv::Mat& weights, const cv::Mat& bias);

// x / ||x||_2 in place (a zero vector stays zero).
void l2_normalize(cv::Mat& row);

}  // namespace vprbench::cnn
