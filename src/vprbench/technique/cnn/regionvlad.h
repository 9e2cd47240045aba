#pragma once
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/spec.h"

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

// The regionvlad spec read into its parts without reading the vocabulary: what the technique and its
// vocabulary trainer (regionvlad_vocabulary.h) share. Reads every parameter, rejects unknown ones, and
// throws vprbench::Error when the mean file is missing; the vocabulary file is only named.
struct RegionVladSetup {
  CnnPipeline pipeline;
  std::string vocabulary_file;
  int regions = 400;
};
RegionVladSetup regionvlad_setup(SpecParams& params);

// Reads a vocabulary file as the technique does: a 2-d numeric .npy, returned as words x dims float32.
cv::Mat read_regionvlad_vocabulary(const std::filesystem::path& file);

}  // namespace vprbench::cnn
