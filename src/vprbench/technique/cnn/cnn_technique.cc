#include "vprbench/technique/cnn/cnn_technique.h"

#include <chrono>
#include <cmath>
#include <thread>

#include "vprbench/core/error.h"
#include "vprbench/technique/cnn/dnn_backends.h"

namespace vprbench::cnn {

namespace {
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

CnnTechnique::CnnTechnique(CnnPipeline pipeline) : pipeline_(std::move(pipeline)) {
  const auto start = std::chrono::steady_clock::now();
  network_ = std::make_unique<Network>(pipeline_.network, pipeline_.source);
  network_->require_layer(pipeline_.output, pipeline_.name);
  const auto& mean = pipeline_.preprocess.mean_image;
  if (!mean.empty() && mean.size[0] != pipeline_.preprocess.channels())
    throw Error(pipeline_.name + ": the mean image has " + std::to_string(mean.size[0]) + " channels, the input " +
                std::to_string(pipeline_.preprocess.channels()));
  // One dummy forward tells the layer's shape (to check the PCA, clusters and projection files against it)
  // and warms one net per core.
  const cv::Mat probe(pipeline_.preprocess.size, CV_8UC3, cv::Scalar(128, 128, 128));
  const cv::Mat blob = pipeline_.preprocess.blob(probe);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  network_->warm_up(blob, {pipeline_.output}, cores);
  sample_output_ = network_->forward(blob, pipeline_.output);
  if (pipeline_.pooling.kind == Pooling::Kind::kNetVlad) {
    int h = 0, w = 0;
    const int channels = channels_by_positions(sample_output_, h, w).rows;
    if (pipeline_.pooling.centroids.empty() || pipeline_.pooling.centroids.cols != channels)
      throw Error(pipeline_.name + ": netvlad pooling needs a cluster file of " + std::to_string(channels) +
                  "-d centroids for layer '" + pipeline_.output + "'");
  }
  const cv::Mat pooled = pipeline_.pooling.apply(sample_output_);
  int dims = static_cast<int>(pooled.total());
  if (!pipeline_.pca_file.empty()) {
    pca_ = read_linear_map(pipeline_.pca_file, pipeline_.pca_mean_file, dims);
    dims = pca_.matrix.rows;
  }
  if (pipeline_.project_dims > 0)
    projection_ = gaussian_projection(pipeline_.project_dims, dims, pipeline_.project_seed, pipeline_.project_copies);
  load_s_ = seconds_since(start);
}

cv::Mat CnnTechnique::describe_features(const cv::Mat& layer_output) const {
  cv::Mat row = pipeline_.pooling.apply(layer_output);
  if (!pca_.empty()) row = pca_.apply(row);
  if (!projection_.empty()) row = projection_.apply(row);
  if (pipeline_.l2) l2_normalize(row);
  return row;
}

Descriptor CnnTechnique::encode(const cv::Mat& bgr) const {
  Descriptor d;
  d.values = describe_features(layer_output(input_blob(bgr)));
  return d;
}

double CnnTechnique::score(const cv::Mat& query, const cv::Mat& ref, Protocol protocol) const {
  const std::size_t n = query.total();
  if (ref.total() != n || query.depth() != ref.depth())
    throw Error(pipeline_.name + ": descriptors of different sizes cannot be compared");
  double acc = 0;
  auto run = [&](auto* q, auto* r) {
    if (pipeline_.score == Score::kDot) {
      for (std::size_t i = 0; i < n; ++i) acc += static_cast<double>(q[i]) * static_cast<double>(r[i]);
      return acc;
    }
    for (std::size_t i = 0; i < n; ++i) acc += std::abs(static_cast<double>(q[i]) - static_cast<double>(r[i]));
    // The original divides by 256 * 256 whatever the size (AMOSNet's 256 x 30 descriptor).
    if (protocol == Protocol::kVprBench) return 1.0 - acc / 65536.0;
    return 1.0 / (1.0 + acc / static_cast<double>(n));
  };
  if (query.depth() == CV_64F) return run(query.ptr<double>(), ref.ptr<double>());
  return run(query.ptr<float>(), ref.ptr<float>());
}

void CnnTechnique::match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                             Protocol protocol) const {
  for (std::size_t r = 0; r < refs.size(); ++r) out_row[r] = score(query.values, refs[r].values, protocol);
}

Descriptor CnnTechnique::to_float64(const Descriptor& descriptor) const {
  Descriptor d;
  descriptor.values.convertTo(d.values, CV_64F);
  return d;
}

std::optional<DenseSimilarity> CnnTechnique::dense_similarity(Protocol protocol) const {
  if (pipeline_.score == Score::kDot) return DenseSimilarity::kDot;
  return protocol == Protocol::kVprBench ? DenseSimilarity::kL1VprBench : DenseSimilarity::kL1Standard;
}

std::string CnnTechnique::backend() const { return pipeline_.network.backend + "/" + pipeline_.network.target; }

std::vector<TechniqueVariant> CnnTechnique::backend_variants() const {
  if (pipeline_.network.chosen_in_spec) return {};
  // backend= and target= end every network technique's canonical spec (finish_network_spec).
  const std::size_t at = pipeline_.spec.rfind(",backend=");
  if (at == std::string::npos) return {};
  std::vector<TechniqueVariant> out;
  for (const auto& [backend, target] : dnn_backend_targets())
    if (!is_cpu_default(backend, target))
      out.push_back(
          {pipeline_.spec.substr(0, at) + ",backend=" + backend + ",target=" + target, backend + "/" + target});
  return out;
}

TechniqueOutput CnnTechnique::evaluate(const Dataset& dataset, const RunContext& context) {
  TechniqueOutput output = ImageTechnique::evaluate(dataset, context);
  output.timing.model_load_s = load_s_;
  return output;
}

}  // namespace vprbench::cnn
