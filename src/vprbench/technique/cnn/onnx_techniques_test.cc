// netvlad and apgem on tiny ONNX graphs written by model_writer (random weights, the published output
// shapes: conv5_3 with 512 channels and K = 64 clusters; 2048 channels for AP-GeM), checked against values
// computed here.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "vprbench/io/image_io.h"
#include "vprbench/io/npy.h"
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/testing/create_as.h"
#include "vprbench/testing/model_writer.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::cnn {
namespace {

namespace mw = testing::model_writer;

// input (1, 3, 48, 64) -> Conv 3x3 stride 16 pad 1 -> Relu named `name` (channels x 3 x 4).
void write_backbone(const std::filesystem::path& file, const std::string& name, int channels) {
  mw::OnnxGraph g;
  g.input_shape = {1, 3, 48, 64};
  g.initializers["w"] = mw::random_tensor({channels, 3, 3, 3}, 7, 0.5f);
  g.initializers["b"] = mw::random_tensor({channels}, 8, 0.1f);
  g.nodes.push_back(
      {"Conv",
       {"input", "w", "b"},
       {"conv"},
       {mw::ints("kernel_shape", {3, 3}), mw::ints("strides", {16, 16}), mw::ints("pads", {1, 1, 1, 1})}});
  g.nodes.push_back({"Relu", {"conv"}, {name}, {}});
  g.outputs = {name};
  mw::write_onnx(file, g);
}

cv::Mat normalized_rgb(const cv::Mat& bgr, cv::Size size, int interp) {
  cv::Mat small, f;
  cv::resize(bgr, small, size, 0, 0, interp);
  small.convertTo(f, CV_32F, 1.0 / 255);
  cv::cvtColor(f, f, cv::COLOR_BGR2RGB);
  const float mean[3] = {0.485f, 0.456f, 0.406f}, std[3] = {0.229f, 0.224f, 0.225f};
  for (int y = 0; y < f.rows; ++y)
    for (int x = 0; x < f.cols; ++x)
      for (int c = 0; c < 3; ++c) f.at<cv::Vec3f>(y, x)[c] = (f.at<cv::Vec3f>(y, x)[c] - mean[c]) / std[c];
  return f;
}

TEST(NetVlad, TinyConv53WithClusterAndPcaFiles) {
  VPRBENCH_REQUIRE_SHARED(img, "datasets/corridor/query/7.jpg");
  testing::TempDir tmp;
  const auto model = tmp.path() / "netvlad.onnx";
  write_backbone(model, "conv5_3", 512);
  const int k = 64, c = 512, out = 16;
  const auto centroids = mw::random_tensor({k, c}, 21, 0.05f);
  const auto assign = mw::random_tensor({k, c + 1}, 22, 1.0f);
  const auto pca = mw::random_tensor({out, k * c + 1}, 23, 1.0f);
  write_npy(tmp.path() / "c.npy", centroids.values.data(), {64, 512});
  write_npy(tmp.path() / "a.npy", assign.values.data(), {64, 513});
  write_npy(tmp.path() / "p.npy", pca.values.data(), {16, 64 * 512 + 1});
  const auto cnn = testing::create_as<CnnTechnique>(
      "netvlad:model=" + model.string() + ",layer=conv5_3,size=64x48,clusters=" + (tmp.path() / "c.npy").string() +
      ",assign=" + (tmp.path() / "a.npy").string() + ",pca=" + (tmp.path() / "p.npy").string());
  const cv::Mat bgr = read_image_bgr(img);
  // Pre-processing: cubic resize, RGB (queries and refs alike), ImageNet mean/std.
  const cv::Mat want_in = normalized_rgb(bgr, {64, 48}, cv::INTER_CUBIC);
  const cv::Mat blob = cnn->input_blob(bgr);
  for (int y = 0; y < 48; y += 5)
    for (int x = 0; x < 64; x += 3)
      for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(blob.ptr<float>(0, ch, y)[x], want_in.at<cv::Vec3f>(y, x)[ch], 1e-5);
  // The layer, straight from OpenCV.
  cv::dnn::Net net = cv::dnn::readNetFromONNX(model.string());
  net.setInput(blob);
  const cv::Mat fmap = net.forward("conv5_3");
  ASSERT_EQ(fmap.size[1], 512);
  const int n = fmap.size[2] * fmap.size[3];
  // NetVLAD computed here in double: L2 per position, softmax(W x + b), residual sums, intra-norm, L2, PCA, L2.
  std::vector<std::vector<double>> x(n, std::vector<double>(c));
  for (int i = 0; i < n; ++i) {
    double norm = 0;
    for (int d = 0; d < c; ++d) norm += std::pow(fmap.ptr<float>(0, d)[i], 2);
    for (int d = 0; d < c; ++d) x[i][d] = fmap.ptr<float>(0, d)[i] / std::sqrt(norm);
  }
  std::vector<double> vlad(static_cast<std::size_t>(k) * c, 0.0);
  for (int i = 0; i < n; ++i) {
    std::vector<double> logit(k);
    for (int j = 0; j < k; ++j) {
      logit[j] = assign.values[j * (c + 1) + c];
      for (int d = 0; d < c; ++d) logit[j] += assign.values[j * (c + 1) + d] * x[i][d];
    }
    const double top = *std::max_element(logit.begin(), logit.end());
    double total = 0;
    for (double& l : logit) total += (l = std::exp(l - top));
    for (int j = 0; j < k; ++j)
      for (int d = 0; d < c; ++d) vlad[j * c + d] += logit[j] / total * (x[i][d] - centroids.values[j * c + d]);
  }
  for (int j = 0; j < k; ++j) {
    double norm = 0;
    for (int d = 0; d < c; ++d) norm += vlad[j * c + d] * vlad[j * c + d];
    for (int d = 0; d < c; ++d) vlad[j * c + d] /= std::sqrt(norm);
  }
  std::vector<double> y(out);
  double ynorm = 0;
  for (int r = 0; r < out; ++r) {
    y[r] = pca.values[static_cast<std::size_t>(r) * (k * c + 1) + k * c];
    for (int i = 0; i < k * c; ++i)
      y[r] += pca.values[static_cast<std::size_t>(r) * (k * c + 1) + i] * vlad[i] / std::sqrt(double(k));
    ynorm += y[r] * y[r];
  }
  const Descriptor d = cnn->encode(bgr);
  ASSERT_EQ(d.values.total(), static_cast<std::size_t>(out));
  for (int r = 0; r < out; ++r) EXPECT_NEAR(d.values.at<float>(0, r), y[r] / std::sqrt(ynorm), 1e-4) << r;
}

TEST(ApGem, TinyResNetStageWithGem) {
  VPRBENCH_REQUIRE_SHARED(img, "datasets/corridor/ref/9.jpg");
  testing::TempDir tmp;
  const auto model = tmp.path() / "apgem.onnx";
  write_backbone(model, "layer4", 2048);
  const auto cnn =
      testing::create_as<CnnTechnique>("apgem:model=" + model.string() + ",layer=layer4,pool=gem:p=3,size=64x48");
  const cv::Mat bgr = read_image_bgr(img);
  const cv::Mat want_in = normalized_rgb(bgr, {64, 48}, cv::INTER_LINEAR);
  const cv::Mat blob = cnn->input_blob(bgr);
  for (int y = 0; y < 48; y += 7)
    for (int x = 0; x < 64; x += 5)
      for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(blob.ptr<float>(0, ch, y)[x], want_in.at<cv::Vec3f>(y, x)[ch], 1e-5);
  const cv::Mat fmap = cnn->layer_output(blob);
  ASSERT_EQ(fmap.size[1], 2048);
  const int n = fmap.size[2] * fmap.size[3];
  std::vector<double> g(2048);
  double norm = 0;
  for (int ch = 0; ch < 2048; ++ch) {
    double s = 0;
    for (int i = 0; i < n; ++i) s += std::pow(std::max<double>(fmap.ptr<float>(0, ch)[i], 1e-6), 3);
    g[ch] = std::cbrt(s / n);
    norm += g[ch] * g[ch];
  }
  const Descriptor d = cnn->encode(bgr);
  ASSERT_EQ(d.values.total(), 2048u);
  for (int ch = 0; ch < 2048; ++ch) ASSERT_NEAR(d.values.at<float>(0, ch), g[ch] / std::sqrt(norm), 1e-5) << ch;
}

}  // namespace
}  // namespace vprbench::cnn
