#include "vprbench/technique/cnn/spec_helpers.h"

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"

namespace vprbench::cnn {

namespace {
double parse_number(const std::string& text) {
  std::size_t used = 0;
  const double value = std::stod(text, &used);
  if (used != text.size()) throw std::invalid_argument(text);
  return value;
}

cv::Mat read_matrix(const std::string& file, const std::string& what) {
  const NpyArray array = read_npy(file, false);
  if (!array.is_numeric() || array.shape.size() != 2 || array.shape[0] == 0 || array.shape[1] == 0)
    throw Error(file + ": " + what + " must be a 2-d numeric array");
  const auto values = array.to_floats();
  return cv::Mat(static_cast<int>(array.shape[0]), static_cast<int>(array.shape[1]), CV_32F,
                 const_cast<float*>(values.data()))
      .clone();
}
}  // namespace

cv::Size parse_size(const std::string& text, const std::string& key, const std::string& technique) {
  const auto x = text.find('x');
  try {
    if (x != std::string::npos) {
      const int w = static_cast<int>(parse_number(text.substr(0, x)));
      const int h = static_cast<int>(parse_number(text.substr(x + 1)));
      if (w > 0 && h > 0) return {w, h};
    }
  } catch (const std::exception&) {
  }
  throw Error(technique + ": parameter '" + key + "' must be WIDTHxHEIGHT (e.g. 224x224), got '" + text + "'");
}

double parse_fraction(const std::string& text, const std::string& key, const std::string& technique) {
  try {
    const auto slash = text.find('/');
    if (slash == std::string::npos) return parse_number(text);
    const double den = parse_number(text.substr(slash + 1));
    if (den != 0) return parse_number(text.substr(0, slash)) / den;
  } catch (const std::exception&) {
  }
  throw Error(technique + ": parameter '" + key + "' must be a number or a fraction such as 1/255, got '" + text + "'");
}

PreprocessParams read_preprocess_params(SpecParams& params, const std::string& technique) {
  PreprocessParams out;
  Preprocess& p = out.preprocess;
  p.size = parse_size(params.get_string("size", "224x224", "input WIDTHxHEIGHT"), "size", technique);
  const std::string colour = params.get_string("colour", "rgb", "channel order fed to the network: rgb, bgr or gray");
  if (colour != "rgb" && colour != "bgr" && colour != "gray")
    throw Error(technique + ": parameter 'colour' must be rgb, bgr or gray, got '" + colour + "'");
  p.rgb = colour == "rgb";
  p.gray = colour == "gray";
  p.scale = parse_fraction(params.get_string("scale", "1/255", "multiplies the 0..255 pixels"), "scale", technique);
  p.mean = parse_triple(params.get_string("mean", "0", "per-channel mean after scaling, in network order (a/b/c)"),
                        "mean", technique);
  p.std = parse_triple(params.get_string("std", "1", "per-channel std after scaling, in network order (a/b/c)"), "std",
                       technique);
  out.mean_file = params.get_string("mean_file", "", "per-pixel mean: .npy (C,H,W) or Caffe .binaryproto");
  p.interpolation =
      parse_interpolation(params.get_string("interp", "linear", "resize: linear, cubic, area, nearest"), technique);
  p.resize_float =
      params.get_bool("resize_float", false, "resize float values (Caffe Transformer) instead of 8-bit pixels");
  p.equalize_y = params.get_bool("equalize", false, "YUV histogram equalisation of Y first");
  return out;
}

void load_preprocess_files(PreprocessParams& p) {
  if (!p.mean_file.empty()) p.preprocess.mean_image = read_mean_file(p.mean_file);
}

PoolingParams read_pooling_params(SpecParams& params, const std::string& technique) {
  PoolingParams out;
  out.pooling = parse_pooling(params.get_string("pool", "flatten", "flatten, gap, mac, gem[:p=3], rmac, spp, netvlad"),
                              technique);
  out.clusters = params.get_string("clusters", "", "netvlad: centroids .npy (K, C)");
  out.assign = params.get_string("assign", "", "netvlad: assignment weights|bias .npy (K, C+1)");
  out.alpha = params.get_double("alpha", 100.0, "netvlad: assignment sharpness without an assign file");
  return out;
}

void load_pooling_files(PoolingParams& p, const std::string& technique) {
  if (p.pooling.kind != Pooling::Kind::kNetVlad) return;
  if (p.clusters.empty()) throw Error(technique + ": pool=netvlad needs clusters=<centroids .npy>");
  read_netvlad_clusters(p.clusters, p.assign, p.alpha, p.pooling.centroids, p.pooling.assign_weights,
                        p.pooling.assign_bias);
}

CnnPipeline read_network_files(SpecParams& params, const NetworkFiles& files) {
  CnnPipeline p;
  p.name = files.technique;
  p.source = {files.technique, files.where};
  p.network.model = params.get_string("model", files.model, files.model_help);
  if (files.has_config) p.network.config = params.get_string("config", files.config, files.config_help);
  return p;
}

void finish_network_spec(SpecParams& params, CnnPipeline& p) {
  p.network.backend = params.get_string("backend", "default", "OpenCV DNN backend: default, opencv, cuda, vkcom, ...");
  p.network.target =
      params.get_string("target", "cpu", "OpenCV DNN target: cpu, opencl, opencl_fp16, cuda, cuda_fp16, ...");
  p.network.chosen_in_spec = params.given("backend") || params.given("target");
  params.reject_unknown();
  p.spec = params.canonical_spec();
}

void read_netvlad_clusters(const std::string& centroids_file, const std::string& assign_file, double alpha,
                           cv::Mat& centroids, cv::Mat& weights, cv::Mat& bias) {
  centroids = read_matrix(centroids_file, "NetVLAD centroids (K, C)");
  const int k = centroids.rows, c = centroids.cols;
  if (!assign_file.empty()) {
    const cv::Mat assign = read_matrix(assign_file, "NetVLAD assignment (K, C + 1)");
    if (assign.rows != k || assign.cols != c + 1)
      throw Error(assign_file + ": NetVLAD assignment must have shape (" + std::to_string(k) + ", " +
                  std::to_string(c + 1) + ") for " + centroids_file);
    weights = assign.colRange(0, c).clone();
    bias = assign.col(c).t();
    bias = bias.clone();
    return;
  }
  // NetVLAD's initialisation: w_k = 2 alpha c_k, b_k = -alpha |c_k|^2 (softmax of -alpha |x - c_k|^2).
  weights = centroids * (2.0 * alpha);
  bias = cv::Mat(1, k, CV_32F);
  for (int i = 0; i < k; ++i)
    bias.at<float>(0, i) = static_cast<float>(-alpha * centroids.row(i).dot(centroids.row(i)));
}

}  // namespace vprbench::cnn
