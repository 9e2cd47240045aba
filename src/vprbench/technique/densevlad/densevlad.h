#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "vprbench/technique/densevlad/vocabulary_file.h"
#include "vprbench/technique/image_technique.h"
#include "vprbench/technique/registry.h"

namespace vprbench::densevlad {

// The VLAD of one image before whitening: dense RootSIFT (`sift`), hard-assigned to the model's words,
// residual sums intra-normalised then L2-normalised: 1 x (K*128) CV_32F. Thread-safe.
cv::Mat image_vlad(const cv::Mat& bgr, const DenseVladModel& model, const DenseSiftOptions& sift);

// PCA-whitens (when the model has a whitening) and L2-normalises a VLAD row.
cv::Mat whiten_and_normalize(const cv::Mat& vlad, const DenseVladModel& model);

// DenseVLAD (Torii et al., CVPR 2015): dense RootSIFT at 4 scales on a 640 x 480 grey image, VLAD over
// 128 words with intra-normalisation, PCA-whitening to 4096 dims, L2; score = cosine similarity.
// The vocabulary and whitening come from a file written by `vprbench train-vocabulary`.
class DenseVladTechnique : public ImageTechnique {
 public:
  DenseVladTechnique(std::shared_ptr<const DenseVladModel> model, DenseSiftOptions sift, std::string spec);

  std::string name() const override { return "densevlad"; }
  std::string spec() const override { return spec_; }
  Descriptor encode(const cv::Mat& bgr) const override;
  void match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                 Protocol protocol) const override;
  // One sgemm of the stacked query and ref descriptors.
  void match_all(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs, ScoreMatrix& out,
                 int threads, Protocol protocol, Progress* progress) const override;
  DescriptorInfo describe(const Descriptor& descriptor) const override;
  Descriptor to_float64(const Descriptor& descriptor) const override;

  const DenseVladModel& model() const { return *model_; }
  const DenseSiftOptions& sift() const { return sift_; }

 private:
  std::shared_ptr<const DenseVladModel> model_;
  DenseSiftOptions sift_;
  std::string spec_;
};

}  // namespace vprbench::densevlad
