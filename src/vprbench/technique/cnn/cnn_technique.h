#pragma once
#include <memory>
#include <string>

#include "vprbench/technique/cnn/network.h"
#include "vprbench/technique/cnn/pooling.h"
#include "vprbench/technique/cnn/preprocess.h"
#include "vprbench/technique/cnn/projection.h"
#include "vprbench/technique/image_technique.h"

namespace vprbench::cnn {

// How two descriptors are compared.
enum class Score {
  kDot,  // dot product (cosine on L2-normalised descriptors)
  // L1 distance turned into a similarity: under the vprbench protocol the original's
  // 1 - sum|q - r| / 65536 (unbounded, negative values occur); under standard 1 / (1 + sum|q - r| / D),
  // which ranks the same way but lies in (0, 1].
  kL1,
};

// Everything a network-based technique does, from image to descriptor; the named techniques fill one in.
struct CnnPipeline {
  std::string name;  // for tables: "alexnet", "cnn", ...
  std::string spec;  // canonical spec with every parameter
  NetworkOptions network;
  ModelSource source;
  Preprocess preprocess;
  std::string output;  // layer (ONNX/TF) or blob (Caffe) to read; empty = the network's output
  Pooling pooling;
  std::string pca_file, pca_mean_file;  // optional linear map after pooling
  int project_dims = 0;                 // > 0: Gaussian random projection to this many dims (numpy's legacy randn)
  std::uint32_t project_seed = 0;
  int project_copies = 1;  // see gaussian_projection()
  bool l2 = true;          // L2-normalise the final descriptor
  Score score = Score::kDot;
};

// An ImageTechnique around one network. The model is read once, when the technique is built (reported as
// model_load_s), with one net per core built and run once so the timed encode holds only the work of an image.
class CnnTechnique : public ImageTechnique {
 public:
  explicit CnnTechnique(CnnPipeline pipeline);

  std::string name() const override { return pipeline_.name; }
  std::string spec() const override { return pipeline_.spec; }
  Descriptor encode(const cv::Mat& bgr) const override;
  void match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                 Protocol protocol) const override;
  Descriptor to_float64(const Descriptor& descriptor) const override;
  // ImageTechnique's evaluate plus model_load_s (the model was read when the technique was built).
  TechniqueOutput evaluate(const Dataset& dataset, const RunContext& context) override;
  // Dot or L1 by the search kernels (sgemm, blocked L1): one dense row per image.
  std::optional<DenseSimilarity> dense_similarity(Protocol protocol) const override;

  // The steps of encode, for tests and benchmarks.
  cv::Mat input_blob(const cv::Mat& bgr) const { return pipeline_.preprocess.blob(bgr); }
  cv::Mat layer_output(const cv::Mat& blob) const { return network_->forward(blob, pipeline_.output); }
  // Layer output -> final descriptor row (pooling, PCA, projection, L2). RegionVLAD overrides it.
  virtual cv::Mat describe_features(const cv::Mat& layer_output) const;

  // "opencv/cpu": the backend/target the network runs on.
  std::string backend() const override;
  // The same spec on every other DNN backend/target this OpenCV build offers, unless the spec chose one.
  std::vector<TechniqueVariant> backend_variants() const override;

  const CnnPipeline& pipeline() const { return pipeline_; }
  const Network& network() const { return *network_; }
  // Scores the way match_one does, under a given protocol.
  double score(const cv::Mat& query, const cv::Mat& ref, Protocol protocol) const;

 protected:
  // For subclasses that need the layer's shape before finishing their own set-up.
  const cv::Mat& sample_output() const { return sample_output_; }

 private:
  CnnPipeline pipeline_;
  std::unique_ptr<Network> network_;
  LinearMap pca_, projection_;
  cv::Mat sample_output_;
  double load_s_ = 0;
};

}  // namespace vprbench::cnn
