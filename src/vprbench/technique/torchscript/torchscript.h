#pragma once
#include <memory>
#include <string>

#include "vprbench/technique/cnn/pooling.h"
#include "vprbench/technique/cnn/preprocess.h"
#include "vprbench/technique/cnn/projection.h"
#include "vprbench/technique/image_technique.h"
#include "vprbench/technique/torchscript/output_pooling.h"

namespace vprbench::torchscript {

class TorchModel;

// What `torchscript:` does from image to descriptor: the cnn: pre-processing, the module's forward, the
// output's pooling (cnn: poolings for maps, tokens= for ViT tokens), optional PCA, L2.
struct TorchScriptPipeline {
  std::string spec;  // canonical spec
  std::string model;
  cnn::Preprocess preprocess;
  cnn::Pooling pooling;
  TokenPooling tokens;
  std::string pca_file, pca_mean_file;
  bool l2 = true;
};

// A TorchScript module (torch.jit.trace / torch.jit.script, saved with torch.jit.save) as an image technique.
// The module is loaded, its output shape checked against the pooling and warmed up when the technique is built
// (model_load_s, outside t_e); each encode runs on one libtorch intra-op thread, as the OpenCV path does.
class TorchScriptTechnique : public ImageTechnique {
 public:
  explicit TorchScriptTechnique(TorchScriptPipeline pipeline);
  ~TorchScriptTechnique() override;

  std::string name() const override { return "torchscript"; }
  std::string spec() const override { return pipeline_.spec; }
  Descriptor encode(const cv::Mat& bgr) const override;
  void match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                 Protocol protocol) const override;
  Descriptor to_float64(const Descriptor& descriptor) const override;
  // ImageTechnique's plus model_load_s; evaluate() reaches it too (ImageTechnique::evaluate calls it).
  TechniqueOutput evaluate(const Dataset& dataset, const RunContext& context) override;

  // The steps of encode, for tests.
  cv::Mat input_blob(const cv::Mat& bgr) const { return pipeline_.preprocess.blob(bgr); }
  cv::Mat model_output(const cv::Mat& blob) const;
  cv::Mat describe_output(const cv::Mat& output) const;
  const TorchScriptPipeline& pipeline() const { return pipeline_; }

 private:
  TorchScriptPipeline pipeline_;
  std::unique_ptr<TorchModel> model_;
  cnn::LinearMap pca_;
  double load_s_ = 0;
};

}  // namespace vprbench::torchscript
