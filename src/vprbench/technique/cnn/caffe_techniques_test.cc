// alexnet, amosnet, hybridnet, calc on the original's own Caffe definitions (shared/models/
// vprbench_caffe_definitions) with random weights of the published shapes, written by model_writer.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/io/image_io.h"
#include "vprbench/io/npy.h"
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/create_as.h"
#include "vprbench/testing/model_writer.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::cnn {
namespace {

namespace model_writer = testing::model_writer;
using model_writer::CaffeLayerBlobs;
using model_writer::random_tensor;

// conv weights (out, in / group, k, k) and biases, as the published AlexNet-style definitions have them.
std::vector<CaffeLayerBlobs> convs(const std::vector<std::tuple<std::string, int, int, int>>& layers) {
  std::vector<CaffeLayerBlobs> out;
  std::uint32_t seed = 1;
  for (const auto& [name, o, i, k] : layers)
    out.push_back({name, {random_tensor({o, i, k, k}, seed++, 0.02f), random_tensor({o}, seed++, 0.02f)}});
  return out;
}

// The prototxt text cut by hand just before the layer named `next` (an oracle for the technique's own cut).
std::string cut_before(const std::filesystem::path& prototxt, const std::string& next) {
  std::ifstream in(prototxt);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const auto at = s.find("name: \"" + next + "\"");
  const auto block = s.rfind("layer", at);
  return s.substr(0, block);
}

cv::Mat reference_forward(const std::string& prototxt_text, const std::filesystem::path& weights, const cv::Mat& blob,
                          const std::string& layer) {
  std::vector<uchar> config(prototxt_text.begin(), prototxt_text.end());
  std::ifstream in(weights, std::ios::binary);
  std::vector<uchar> model((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  cv::dnn::Net net = cv::dnn::readNetFromCaffe(config, model);
  net.setInput(blob);
  return net.forward(layer).clone();
}

cv::Mat equalized(const cv::Mat& bgr) {
  cv::Mat yuv, out;
  cv::cvtColor(bgr, yuv, cv::COLOR_BGR2YUV);
  std::vector<cv::Mat> p;
  cv::split(yuv, p);
  cv::equalizeHist(p[0], p[0]);
  cv::merge(p, yuv);
  cv::cvtColor(yuv, out, cv::COLOR_YUV2BGR);
  return out;
}

// |a - b| / |b|: two OpenCV nets on the same input differ by float rounding (their convolutions split the
// work differently), so layers are compared relatively.
double relative(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_L2) / cv::norm(b, cv::NORM_L2); }

double dot(const cv::Mat& a, const cv::Mat& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.total(); ++i) s += double(a.ptr<float>()[i]) * b.ptr<float>()[i];
  return s;
}

TEST(AlexNet, OriginalPrototxtWithRandomWeightsEndToEnd) {
  VPRBENCH_REQUIRE_SHARED(defs, "models/vprbench_caffe_definitions/alexnet/deploy.prototxt");
  VPRBENCH_REQUIRE_SHARED(img0, "datasets/corridor/query/0.jpg");
  VPRBENCH_REQUIRE_SHARED(img1, "datasets/corridor/ref/0.jpg");
  testing::TempDir tmp;
  const auto weights = tmp.path() / "alexnet.caffemodel";
  model_writer::write_caffemodel(weights, convs({{"conv1", 96, 3, 11}, {"conv2", 256, 48, 5}, {"conv3", 384, 256, 3}}));
  const auto cnn = testing::create_as<CnnTechnique>("alexnet:model=" + weights.string() + ",config=" + defs.string() +
                                                    ",project=64");
  const cv::Mat bgr = read_image_bgr(img0);

  // Pre-processing: equalised, cubic 227 x 227 on 8 bits, RGB, /255, no mean.
  cv::Mat small;
  cv::resize(equalized(bgr), small, {227, 227}, 0, 0, cv::INTER_CUBIC);
  const cv::Mat blob = cnn->input_blob(bgr);
  ASSERT_EQ(blob.size[1], 3);
  for (int y = 0; y < 227; y += 13)
    for (int x = 0; x < 227; x += 17)
      for (int c = 0; c < 3; ++c)
        ASSERT_FLOAT_EQ(blob.ptr<float>(0, c, y)[x], small.at<cv::Vec3b>(y, x)[2 - c] / 255.0f);

  // The layer: conv3 after relu3, 384 x 13 x 13, as a hand-cut copy of the definition computes it.
  const cv::Mat conv3 = cnn->layer_output(blob);
  const cv::Mat want = reference_forward(cut_before(defs, "conv4"), weights, blob, "relu3");
  ASSERT_EQ(conv3.total(), 384u * 13 * 13);
  ASSERT_EQ(want.total(), conv3.total());
  EXPECT_LT(relative(conv3.reshape(1, 1), want.reshape(1, 1)), 1e-4);
  double min_value = 0;
  cv::minMaxIdx(conv3.reshape(1, 1), &min_value);
  EXPECT_GE(min_value, 0.0);  // after the ReLU

  // Projection: randn(64, 64896) of np.random.seed(0) (checked against numpy in projection_test), then L2.
  const LinearMap a = gaussian_projection(64, 384 * 13 * 13, 0);
  cv::Mat expected = a.apply(conv3.reshape(1, 1));
  expected /= cv::norm(expected);
  const Descriptor d = cnn->encode(bgr);
  ASSERT_EQ(d.values.total(), 64u);
  EXPECT_LT(relative(d.values, expected), 1e-4);

  // Score: the dot product.
  const Descriptor r = cnn->encode(read_image_bgr(img1));
  double row[1];
  cnn->match_one(d, {r}, row, Protocol::kStandard);
  EXPECT_NEAR(row[0], dot(d.values, r.values), 1e-9);
  EXPECT_LT(row[0], 1.0);
}

TEST(AlexNet, MissingWeightsNameTheFileTechniqueAndSource) {
  try {
    create_technique("alexnet:model=/nonexistent/bvlc_alexnet.caffemodel");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/nonexistent/bvlc_alexnet.caffemodel: model file not found for alexnet"), std::string::npos) << m;
    EXPECT_NE(m.find("dl.caffe.berkeleyvision.org"), std::string::npos) << m;
  }
}

// The 30 regions of the original AMOSNet code, written out as it lists them (row range, column range).
std::vector<std::array<int, 4>> original_regions() {
  std::vector<std::array<int, 4>> r = {{0, 13, 0, 13}};
  const std::vector<std::vector<std::pair<int, int>>> levels = {
      {{0, 6}, {7, 12}}, {{0, 4}, {5, 8}, {9, 12}}, {{0, 3}, {4, 6}, {7, 9}, {10, 12}}};
  for (const auto& level : levels)
    for (const auto& rows : level)
      for (const auto& cols : level) r.push_back({rows.first, rows.second, cols.first, cols.second});
  return r;
}

void check_chen(const std::string& name, const std::string& mean_name) {
  const auto root = testing::shared_dir();
  if (!root) GTEST_SKIP() << "shared/ folder not found";
  const auto dir = *root / "models/vprbench_caffe_definitions" / name;
  const auto img0 = *root / "datasets/corridor/query/0.jpg", img1 = *root / "datasets/corridor/ref/5.jpg";
  if (!std::filesystem::exists(dir / "deploy.prototxt") || !std::filesystem::exists(img0))
    GTEST_SKIP() << dir << " missing";
  testing::TempDir tmp;
  const auto weights = tmp.path() / "w.caffemodel";
  model_writer::write_caffemodel(weights, convs({{"conv1", 96, 3, 11},
                                                 {"conv2", 256, 48, 5},
                                                 {"conv3", 384, 256, 3},
                                                 {"conv4", 384, 192, 3},
                                                 {"conv5", 256, 192, 3}}));
  const auto cnn = testing::create_as<CnnTechnique>(name + ":model=" + weights.string() +
                                                    ",config=" + (dir / "deploy.prototxt").string() +
                                                    ",mean=" + (dir / mean_name).string());
  const cv::Mat bgr = read_image_bgr(img0);

  // Pre-processing: float bilinear resize to 227, BGR 0..255, minus the (3, 256, 256) mean resized to 227.
  const NpyArray mean = read_npy(dir / mean_name);
  ASSERT_EQ(mean.shape, (std::vector<std::size_t>{3, 256, 256}));
  cv::Mat f, small;
  bgr.convertTo(f, CV_32F);
  cv::resize(f, small, {227, 227}, 0, 0, cv::INTER_LINEAR);
  const cv::Mat blob = cnn->input_blob(bgr);
  for (int c = 0; c < 3; ++c) {
    cv::Mat m(256, 256, CV_32F), mr;
    for (int y = 0; y < 256; ++y)
      for (int x = 0; x < 256; ++x) m.at<float>(y, x) = static_cast<float>(mean.as_double((c * 256 + y) * 256 + x));
    cv::resize(m, mr, {227, 227}, 0, 0, cv::INTER_LINEAR);
    for (int y = 0; y < 227; y += 11)
      for (int x = 0; x < 227; x += 7)
        ASSERT_NEAR(blob.ptr<float>(0, c, y)[x], small.at<cv::Vec3f>(y, x)[c] - mr.at<float>(y, x), 1e-3);
  }

  // The layer: conv5 after relu5, 256 x 13 x 13.
  const cv::Mat conv5 = cnn->layer_output(blob);
  const cv::Mat want = reference_forward(
      cut_before(dir / "deploy.prototxt", name == "amosnet" || name == "hybridnet" ? "conv6" : "pool5"), weights, blob,
      "relu5");
  ASSERT_EQ(conv5.total(), 256u * 13 * 13);
  EXPECT_LT(relative(conv5.reshape(1, 1), want.reshape(1, 1)), 1e-4);

  // Pooling: per channel, the max over each of the original's 30 regions, channel-major.
  const Descriptor d = cnn->encode(bgr);
  ASSERT_EQ(d.values.total(), 256u * 30);
  const auto regions = original_regions();
  ASSERT_EQ(regions.size(), 30u);
  for (int c = 0; c < 256; ++c)
    for (int k = 0; k < 30; ++k) {
      float best = -1e30f;
      for (int y = regions[k][0]; y < regions[k][1]; ++y)
        for (int x = regions[k][2]; x < regions[k][3]; ++x) best = std::max(best, conv5.ptr<float>(0, c, y)[x]);
      ASSERT_FLOAT_EQ(d.values.ptr<float>()[c * 30 + k], best) << c << " " << k;
    }

  // Scores: 1 - L1 / 65536 under vprbench; 1 / (1 + L1 / 7680) under standard.
  const Descriptor r = cnn->encode(read_image_bgr(img1));
  double l1 = 0;
  for (int i = 0; i < 7680; ++i) l1 += std::abs(double(d.values.ptr<float>()[i]) - r.values.ptr<float>()[i]);
  EXPECT_NEAR(cnn->score(d.values, r.values, Protocol::kVprBench), 1.0 - l1 / 65536.0, 1e-9);
  EXPECT_NEAR(cnn->score(d.values, r.values, Protocol::kStandard), 1.0 / (1.0 + l1 / 7680.0), 1e-12);
  EXPECT_DOUBLE_EQ(cnn->score(d.values, d.values, Protocol::kStandard), 1.0);
}

TEST(AmosNet, OriginalPrototxtAndMeanWithRandomWeightsEndToEnd) { check_chen("amosnet", "amosnet_mean.npy"); }
TEST(HybridNet, OriginalPrototxtAndMeanWithRandomWeightsEndToEnd) { check_chen("hybridnet", "hybridnet_mean.npy"); }

TEST(Calc, OriginalPrototxtWithRandomWeightsEndToEnd) {
  VPRBENCH_REQUIRE_SHARED(defs, "models/vprbench_caffe_definitions/calc/deploy.prototxt");
  VPRBENCH_REQUIRE_SHARED(img0, "datasets/corridor/query/3.jpg");
  testing::TempDir tmp;
  const auto weights = tmp.path() / "calc.caffemodel";
  model_writer::write_caffemodel(weights, convs({{"conv1", 64, 1, 5}, {"conv2", 128, 64, 4}, {"conv3", 4, 128, 3}}));
  const auto cnn = testing::create_as<CnnTechnique>("calc:model=" + weights.string() + ",config=" + defs.string());
  const cv::Mat bgr = read_image_bgr(img0);
  // Equalised, grey, cubic 160 x 120 on 8 bits, /255.
  cv::Mat gray, small;
  cv::cvtColor(equalized(bgr), gray, cv::COLOR_BGR2GRAY);
  cv::resize(gray, small, {160, 120}, 0, 0, cv::INTER_CUBIC);
  const cv::Mat blob = cnn->input_blob(bgr);
  ASSERT_EQ(blob.size[1], 1);
  ASSERT_EQ(blob.size[2], 120);
  for (int y = 0; y < 120; y += 7)
    for (int x = 0; x < 160; x += 9) ASSERT_FLOAT_EQ(blob.ptr<float>(0, 0, y)[x], small.at<uchar>(y, x) / 255.0f);
  // The `descriptor` blob: 4 x 14 x 19 = 1064 values, L2-normalised.
  const cv::Mat raw = cnn->layer_output(blob);
  ASSERT_EQ(raw.total(), 1064u);
  const cv::Mat want = reference_forward(cut_before(defs, "descriptor") + "\n", weights, blob, "relu3");
  EXPECT_LT(relative(raw.reshape(1, 1), want.reshape(1, 1)), 1e-4);
  const Descriptor d = cnn->encode(bgr);
  // Pre-processing leaves the caller's image alone (a second run gives the same input).
  EXPECT_EQ(cv::norm(cnn->input_blob(bgr).reshape(1, 1), blob.reshape(1, 1), cv::NORM_INF), 0.0);
  cv::Mat expected = want.reshape(1, 1) / cv::norm(want);
  EXPECT_LT(relative(d.values, expected), 1e-4);
  double row[1];
  cnn->match_one(d, {d}, row, Protocol::kStandard);
  EXPECT_NEAR(row[0], 1.0, 1e-6);
}

}  // namespace
}  // namespace vprbench::cnn
