#pragma once
#include <string>

#include <opencv2/core.hpp>

#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/spec.h"

namespace vprbench::cnn {

// A network technique's model files (the defaults of its model= and config=) and where the published
// ones come from, named in the error when a file is missing.
struct NetworkFiles {
  std::string technique;  // "alexnet": also the pipeline's name
  std::string where;
  std::string model = "";  // default of model= ("": none, the user names the file)
  std::string model_help = "Caffe weights";
  bool has_config = true;   // false for an ONNX export (one file): no config= parameter
  std::string config = "";  // default of config=
  std::string config_help = "Caffe prototxt";
};

// Reads model= and config=, the first parameters of every network spec, into a pipeline named after the
// technique; the recipe fills in the rest.
CnnPipeline read_network_files(SpecParams& params, const NetworkFiles& files);

// Reads backend= and target= (the last parameters of every network spec, so that they end its canonical
// spec), rejects unknown parameters and records the canonical spec in `p`.
void finish_network_spec(SpecParams& params, CnnPipeline& p);

// The pre-processing keys of every generic network technique (`cnn:`, `torchscript:`), read in this order:
// size, colour, scale, mean, std, mean_file, interp, resize_float, equalize. The mean file is only named here;
// load_preprocess_files reads it once the spec is known to be valid.
struct PreprocessParams {
  Preprocess preprocess;
  std::string mean_file;
};
PreprocessParams read_preprocess_params(SpecParams& params, const std::string& technique);
void load_preprocess_files(PreprocessParams& p);

// The pooling keys of those techniques: pool, clusters, assign, alpha (NetVLAD's files are read by
// load_pooling_files).
struct PoolingParams {
  Pooling pooling;
  std::string clusters, assign;
  double alpha = 100.0;
};
PoolingParams read_pooling_params(SpecParams& params, const std::string& technique);
void load_pooling_files(PoolingParams& p, const std::string& technique);

// "640x480" -> (640, 480). Throws vprbench::Error naming the technique and key.
cv::Size parse_size(const std::string& text, const std::string& key, const std::string& technique);
// "1/255", "0.5" -> number. Throws vprbench::Error.
double parse_fraction(const std::string& text, const std::string& key, const std::string& technique);
// Reads a (K, C) float array of NetVLAD centroids, and optional (K, C + 1) assignment weights | bias;
// without them the assignment is NetVLAD's initialisation from the centroids (alpha = `alpha`).
void read_netvlad_clusters(const std::string& centroids_file, const std::string& assign_file, double alpha,
                           cv::Mat& centroids, cv::Mat& weights, cv::Mat& bias);

}  // namespace vprbench::cnn
