// The `cnn` technique on a real pretrained network: the MobileNetV2 of shared/models/mobilenet_v2_nsfwjs,
// checked against the outputs tfjs computed for its test vectors (an independent implementation).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "vprbench/core/error.h"
#include "vprbench/io/image_io.h"
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/create_as.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::cnn {
namespace {

std::vector<float> read_f32(const std::filesystem::path& file, std::size_t count) {
  std::ifstream in(file, std::ios::binary);
  std::vector<float> values(count);
  in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(count * sizeof(float)));
  EXPECT_EQ(static_cast<std::size_t>(in.gcount()), count * sizeof(float)) << file;
  return values;
}

// NHWC values of image n -> the NCHW element (c, y, x).
float nhwc(const std::vector<float>& v, int n, int h, int w, int c_count, int c, int y, int x) {
  return v[((static_cast<std::size_t>(n) * h + y) * w + x) * c_count + c];
}

TEST(GenericCnn, MobileNetV2MatchesTfjsOnTestVectors) {
  VPRBENCH_REQUIRE_SHARED(dir, "models/mobilenet_v2_nsfwjs");
  const auto cnn = testing::create_as<CnnTechnique>("cnn:model=" + (dir / "model.onnx").string() +
                                                    ",layer=dense_3,pool=flatten,l2=false");
  const auto inputs = read_f32(dir / "test_vectors/inputs_nhwc_3x224x224x3.f32", 3 * 224 * 224 * 3);
  const int dims[] = {3, 3, 224, 224};
  cv::Mat blob(4, dims, CV_32F);
  for (int n = 0; n < 3; ++n)
    for (int c = 0; c < 3; ++c)
      for (int y = 0; y < 224; ++y)
        for (int x = 0; x < 224; ++x) blob.ptr<float>(n, c, y)[x] = nhwc(inputs, n, 224, 224, 3, c, y, x);

  struct Output {
    std::string name;
    int c, h, w;
  };
  const std::vector<Output> outputs = {
      {"block_10_project_BN", 96, 14, 14}, {"out_relu", 1280, 7, 7}, {"flatten_1", 1280, 1, 1}, {"dense_3", 5, 1, 1}};
  std::vector<std::string> names;
  for (const auto& o : outputs) names.push_back(o.name);
  const auto results = cnn->network().forward(blob, names);
  ASSERT_EQ(results.size(), outputs.size());
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const auto& o = outputs[k];
    const auto expected = read_f32(dir / ("test_vectors/expected_" + o.name + ".f32"), 3u * o.c * o.h * o.w);
    ASSERT_EQ(results[k].total(), expected.size()) << o.name;
    const float* got = results[k].ptr<float>();
    double worst = 0;
    for (int n = 0; n < 3; ++n)
      for (int c = 0; c < o.c; ++c)
        for (int y = 0; y < o.h; ++y)
          for (int x = 0; x < o.w; ++x) {
            const double g = got[((static_cast<std::size_t>(n) * o.c + c) * o.h + y) * o.w + x];
            worst = std::max(worst, std::abs(g - nhwc(expected, n, o.h, o.w, o.c, c, y, x)));
          }
    EXPECT_LT(worst, 1e-4) << o.name;
  }
}

// Pre-processing (decode, bilinear resize to 224, RGB, /255) reproduces the test vector made from
// corridor/query/0.jpg, and encode() with no pooling gives tfjs's flatten_1 for it.
TEST(GenericCnn, EncodeReproducesTestVectorPreprocessingAndOutput) {
  VPRBENCH_REQUIRE_SHARED(dir, "models/mobilenet_v2_nsfwjs");
  VPRBENCH_REQUIRE_SHARED(image, "datasets/corridor/query/0.jpg");
  const auto cnn =
      testing::create_as<CnnTechnique>("cnn:model=" + (dir / "model.onnx").string() + ",layer=flatten_1,l2=false");
  const cv::Mat bgr = read_image_bgr(image);
  const cv::Mat blob = cnn->input_blob(bgr);
  const auto inputs = read_f32(dir / "test_vectors/inputs_nhwc_3x224x224x3.f32", 224 * 224 * 3);
  double worst = 0;
  for (int c = 0; c < 3; ++c)
    for (int y = 0; y < 224; ++y)
      for (int x = 0; x < 224; ++x)
        worst = std::max(worst, std::abs(double(blob.ptr<float>(0, c, y)[x]) - nhwc(inputs, 0, 224, 224, 3, c, y, x)));
  EXPECT_LT(worst, 1e-6);
  const Descriptor d = cnn->encode(bgr);
  const auto expected = read_f32(dir / "test_vectors/expected_flatten_1.f32", 1280);
  ASSERT_EQ(d.values.total(), 1280u);
  for (int i = 0; i < 1280; ++i) ASSERT_NEAR(d.values.at<float>(0, i), expected[i], 1e-4) << i;
}

// Poolings on out_relu against values computed here from tfjs's out_relu: gap (= tfjs's own flatten_1),
// mac, gem:p=3, each L2-normalised.
TEST(GenericCnn, PoolingsOfOutReluMatchIndependentValues) {
  VPRBENCH_REQUIRE_SHARED(dir, "models/mobilenet_v2_nsfwjs");
  VPRBENCH_REQUIRE_SHARED(image, "datasets/corridor/query/0.jpg");
  const auto relu = read_f32(dir / "test_vectors/expected_out_relu.f32", 7 * 7 * 1280);
  const auto flat = read_f32(dir / "test_vectors/expected_flatten_1.f32", 1280);
  const cv::Mat bgr = read_image_bgr(image);
  for (const std::string pool : {"gap", "mac", "gem:p=3"}) {
    const auto cnn =
        testing::create_as<CnnTechnique>("cnn:model=" + (dir / "model.onnx").string() + ",layer=out_relu,pool=" + pool);
    std::vector<double> want(1280);
    for (int c = 0; c < 1280; ++c) {
      double acc = 0;
      for (int i = 0; i < 49; ++i) {
        const double v = relu[static_cast<std::size_t>(i) * 1280 + c];
        if (pool == "gap") acc += v / 49;
        if (pool == "mac") acc = std::max(acc, v);
        if (pool == "gem:p=3") acc += std::pow(std::max(v, 1e-6), 3) / 49;
      }
      want[c] = pool == "gem:p=3" ? std::cbrt(acc) : acc;
      if (pool == "gap") {
        EXPECT_NEAR(want[c], flat[c], 1e-4);
      }
    }
    double norm = 0;
    for (double v : want) norm += v * v;
    norm = std::sqrt(norm);
    const Descriptor d = cnn->encode(bgr);
    ASSERT_EQ(d.values.total(), 1280u) << pool;
    for (int c = 0; c < 1280; ++c) ASSERT_NEAR(d.values.at<float>(0, c), want[c] / norm, 2e-5) << pool << " " << c;
  }
}

TEST(GenericCnn, BadSpecsGiveOneLineErrors) {
  VPRBENCH_REQUIRE_SHARED(dir, "models/mobilenet_v2_nsfwjs");
  const std::string model = (dir / "model.onnx").string();
  auto message = [](const std::string& spec) {
    try {
      create_technique(spec);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("cnn").find("'model' is required"), std::string::npos);
  EXPECT_NE(message("cnn:model=/nonexistent/m.onnx").find("/nonexistent/m.onnx: model file not found for cnn"),
            std::string::npos);
  EXPECT_NE(message("cnn:model=" + model + ",layer=no_such_layer").find("model.onnx"), std::string::npos);
  EXPECT_NE(message("cnn:model=" + model + ",pool=median").find("parameter 'pool'"), std::string::npos);
  EXPECT_NE(message("cnn:model=" + model + ",target=cuda").find("no DNN backend/target"), std::string::npos);
  EXPECT_NE(message("cnn:model=" + model + ",size=big").find("WIDTHxHEIGHT"), std::string::npos);
  for (const std::string& spec : {std::string("cnn"), "cnn:model=" + model + ",layer=no_such_layer"})
    EXPECT_EQ(message(spec).find('\n'), std::string::npos) << spec;
}

}  // namespace
}  // namespace vprbench::cnn
