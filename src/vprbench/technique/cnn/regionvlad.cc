// `regionvlad` (Khaliq et al. 2019): AlexNet-Places365 conv3, the 400 most energetic regions, VLAD over a
// 256-word vocabulary with signed square root and L2; score = dot product (the sum of per-word dots).
#include "vprbench/technique/cnn/regionvlad.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/cnn/spec_helpers.h"
#include "vprbench/technique/entries.h"

namespace vprbench::cnn {

cv::Mat regionvlad_rois(const cv::Mat& features, int count) {
  int h = 0, w = 0;
  const cv::Mat cxn = channels_by_positions(features, h, w);
  const int channels = cxn.rows;
  struct Region {
    double energy;
    int r0, c0, r1, c1;  // bounding box, half-open
  };
  std::vector<Region> regions;
  std::vector<int> label(static_cast<std::size_t>(h * w));
  std::vector<int> stack;
  for (int c = 0; c < channels; ++c) {
    const float* map = cxn.ptr<float>(c);
    std::fill(label.begin(), label.end(), 0);
    // Raster order of each region's first pixel = skimage's label order.
    for (int start = 0; start < h * w; ++start) {
      const auto value = static_cast<long long>(map[start]);  // truncation toward zero, as astype(int)
      if (value == 0 || label[start]) continue;
      Region region{0, h, w, 0, 0};
      double sum = 0;
      int size = 0;
      stack.assign(1, start);
      label[start] = 1;
      while (!stack.empty()) {
        const int p = stack.back();
        stack.pop_back();
        const int y = p / w, x = p % w;
        sum += map[p];
        ++size;
        region.r0 = std::min(region.r0, y);
        region.c0 = std::min(region.c0, x);
        region.r1 = std::max(region.r1, y + 1);
        region.c1 = std::max(region.c1, x + 1);
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int ny = y + dy, nx = x + dx;
            if (ny < 0 || ny >= h || nx < 0 || nx >= w) continue;
            const int q = ny * w + nx;
            if (!label[q] && static_cast<long long>(map[q]) == value) {
              label[q] = 1;
              stack.push_back(q);
            }
          }
      }
      region.energy = sum / size;
      regions.push_back(region);
    }
  }
  std::vector<double> energies;
  for (const auto& r : regions) energies.push_back(r.energy);
  std::vector<double> sorted = energies;
  std::stable_sort(sorted.begin(), sorted.end(), std::greater<double>());
  cv::Mat rois = cv::Mat::zeros(count, channels, CV_32F);
  for (int k = 0; k < count && k < static_cast<int>(sorted.size()); ++k) {
    const auto first = std::find(energies.begin(), energies.end(), sorted[k]) - energies.begin();
    const Region& r = regions[static_cast<std::size_t>(first)];
    float* out = rois.ptr<float>(k);
    for (int c = 0; c < channels; ++c) {
      const float* map = cxn.ptr<float>(c);
      double s = 0;
      for (int y = r.r0; y < r.r1; ++y)
        for (int x = r.c0; x < r.c1; ++x) s += map[y * w + x];
      out[c] = static_cast<float>(s);
    }
  }
  return rois;
}

cv::Mat regionvlad_vlad(const cv::Mat& rois, const cv::Mat& centers) {
  if (rois.cols != centers.cols)
    throw Error("regionvlad: vocabulary words have " + std::to_string(centers.cols) + " dims, the ROIs " +
                std::to_string(rois.cols));
  cv::Mat vlad = cv::Mat::zeros(centers.rows, centers.cols, CV_64F);
  for (int i = 0; i < rois.rows; ++i) {
    const float* x = rois.ptr<float>(i);
    int best = 0;
    double best_d = INFINITY;
    for (int k = 0; k < centers.rows; ++k) {
      const float* c = centers.ptr<float>(k);
      double d = 0;
      for (int j = 0; j < centers.cols; ++j) d += (double(x[j]) - c[j]) * (double(x[j]) - c[j]);
      if (d < best_d) {
        best_d = d;
        best = k;
      }
    }
    double* v = vlad.ptr<double>(best);
    const float* c = centers.ptr<float>(best);
    for (int j = 0; j < centers.cols; ++j) v[j] += double(x[j]) - c[j];
  }
  double norm = 0;
  for (double& v : cv::Mat_<double>(vlad)) {
    v = std::copysign(std::sqrt(std::abs(v)), v);
    norm += v * v;
  }
  norm = std::sqrt(norm);
  cv::Mat out;
  vlad.reshape(1, 1).convertTo(out, CV_32F, norm > 0 ? 1.0 / norm : 1.0);
  return out;
}

RegionVladSetup regionvlad_setup(SpecParams& params) {
  RegionVladSetup setup;
  setup.pipeline = read_network_files(
      params, {.technique = "regionvlad",
               .where = "Places365: http://places2.csail.mit.edu/models_places365/alexnet_places365.caffemodel",
               .model = "models/regionvlad/alexnet_places365.caffemodel",
               .config = "models/regionvlad/deploy_alexnet_places365.prototxt"});
  CnnPipeline& p = setup.pipeline;
  const std::string mean_file =
      params.get_string("mean", "models/regionvlad/places365CNN_mean.binaryproto", "Caffe mean BlobProto");
  setup.vocabulary_file =
      params.get_string("vocabulary", "models/regionvlad/vocabulary_400_256_conv3.npy", "words .npy (256, 384)");
  p.output = params.get_string("layer", "conv3", "blob to read (after its in-place ReLU)");
  setup.regions = params.get_int("regions", 400, "number of regions kept");
  finish_network_spec(params, p);
  p.network.truncate_after_blob = p.output;
  if (setup.regions < 1) throw Error("regionvlad: parameter 'regions' must be at least 1");
  // caffe.io.Transformer as the original sets it up: bilinear resize of the float image to 227,
  // channel swap of the BGR image (the network sees RGB), x255 of /255, minus the mean file's
  // per-channel averages in the file's (BGR) order.
  p.preprocess.size = {227, 227};
  p.preprocess.interpolation = 1;
  p.preprocess.resize_float = true;
  p.preprocess.rgb = true;
  p.preprocess.scale = 1.0;
  if (!std::filesystem::is_regular_file(mean_file))
    throw Error(mean_file +
                ": mean file not found for regionvlad (the Places365 release ships it; see docs/models.md)");
  const cv::Mat mean = read_mean_file(mean_file);
  for (int c = 0; c < 3 && c < mean.size[0]; ++c) {
    const cv::Mat plane(mean.size[1], mean.size[2], CV_32F, const_cast<float*>(mean.ptr<float>(c)));
    p.preprocess.mean[c] = cv::mean(plane)[0];
  }
  return setup;
}

cv::Mat read_regionvlad_vocabulary(const std::filesystem::path& file) {
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file))
    throw Error(name +
                ": vocabulary not found for regionvlad (convert the original's pickle or "
                "train one with `vprbench train-regionvlad-vocabulary`; see docs/models.md)");
  const NpyArray words = read_npy(file, false);
  if (!words.is_numeric() || words.shape.size() != 2 || words.shape[0] == 0)
    throw Error(name + ": a vocabulary must be a 2-d numeric array (words, dims)");
  const auto values = words.to_floats();
  return cv::Mat(static_cast<int>(words.shape[0]), static_cast<int>(words.shape[1]), CV_32F,
                 const_cast<float*>(values.data()))
      .clone();
}

namespace {
class RegionVlad : public CnnTechnique {
 public:
  RegionVlad(CnnPipeline p, cv::Mat vocabulary, int regions)
      : CnnTechnique(std::move(p)), vocabulary_(std::move(vocabulary)), regions_(regions) {
    int h = 0, w = 0;
    const int channels = channels_by_positions(sample_output(), h, w).rows;
    if (vocabulary_.cols != channels)
      throw Error("regionvlad: the vocabulary has " + std::to_string(vocabulary_.cols) + "-d words, layer '" +
                  pipeline().output + "' has " + std::to_string(channels) + " channels");
  }
  cv::Mat describe_features(const cv::Mat& layer_output) const override {
    return regionvlad_vlad(regionvlad_rois(layer_output, regions_), vocabulary_);
  }

 private:
  cv::Mat vocabulary_;
  int regions_;
};
}  // namespace

}  // namespace vprbench::cnn

namespace vprbench {

TechniqueEntry regionvlad_entry() {
  return {"regionvlad", "AlexNet-Places365 conv3 regions (top 400) + VLAD over 256 words, signed sqrt, L2, dot",
          [](const TechniqueSpec&, SpecParams& params) -> std::unique_ptr<Technique> {
            cnn::RegionVladSetup setup = cnn::regionvlad_setup(params);
            cv::Mat vocabulary = cnn::read_regionvlad_vocabulary(setup.vocabulary_file);
            return std::make_unique<cnn::RegionVlad>(std::move(setup.pipeline), std::move(vocabulary), setup.regions);
          }};
}

}  // namespace vprbench
