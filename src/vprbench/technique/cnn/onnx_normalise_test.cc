// normalise_onnx on small graphs written by model_writer in the shapes PyTorch's exporter gives them (Identity
// chains, Clip with min/max inputs, Constant nodes, Reciprocal of a parameter), checked by OpenCV's forward
// against values worked by hand; and the one-line error for a node OpenCV does not support.
#include "vprbench/technique/cnn/onnx_normalise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include <opencv2/dnn.hpp>

#include "vprbench/technique/cnn/network.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/model_writer.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::cnn {
namespace {

namespace mw = testing::model_writer;

std::vector<std::uint8_t> onnx_file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The 8 inputs -2, -1.5, ..., 1.5 as a 1 x 2 x 2 x 2 blob.
cv::Mat ramp_blob() {
  const int dims[] = {1, 2, 2, 2};
  cv::Mat blob(4, dims, CV_32F);
  for (int i = 0; i < 8; ++i) blob.ptr<float>()[i] = -2.0f + 0.5f * i;
  return blob;
}

cv::Mat run_normalised(const std::vector<std::uint8_t>& bytes) {
  cv::dnn::Net net = cv::dnn::readNetFromONNX(bytes);
  net.setInput(ramp_blob());
  return net.forward();
}

TEST(OnnxNormalise, IdentitiesAndClipWithConstantBoundsAsPyTorchWritesThem) {
  // input -> Identity -> Clip(x, min = initializer 0.5, max = Constant node 1.0) -> Identity -> graph output: the
  // shape of torch.clamp(x, 0.5, 1.0) between shared weights at opset 11+.
  testing::TempDir tmp;
  mw::OnnxGraph g;
  g.input_shape = {1, 2, 2, 2};
  g.initializers["lo"] = {{}, {0.5f}};
  g.nodes.push_back({"Identity", {"input"}, {"x1"}, {}});
  g.nodes.push_back({"Constant", {}, {"hi"}, {mw::real("value_float", 1.0f)}});
  g.nodes.push_back({"Clip", {"x1", "lo", "hi"}, {"clipped"}, {}});
  g.nodes.push_back({"Identity", {"clipped"}, {"out"}, {}});
  g.outputs = {"out"};
  mw::write_onnx(tmp.path() / "m.onnx", g);
  const OnnxNormalisation n = normalise_onnx(onnx_file_bytes(tmp.path() / "m.onnx"), "m.onnx");
  // The first Identity is removed; the last writes the graph output, so Clip takes over its name.
  EXPECT_EQ(n.identities_removed, 2);
  EXPECT_EQ(n.clips_rewritten, 1);
  EXPECT_EQ(n.constants_folded, 1);  // the Constant node
  EXPECT_EQ(n.summary(), "removed 2 Identity; 1 Clip min/max inputs -> attributes; folded 1 constant nodes (Constant)");
  const cv::Mat out = run_normalised(n.bytes);
  ASSERT_EQ(out.total(), 8u);
  for (int i = 0; i < 8; ++i) {
    const double x = -2.0 + 0.5 * i;
    EXPECT_FLOAT_EQ(out.ptr<float>()[i], static_cast<float>(std::min(1.0, std::max(0.5, x)))) << i;
  }
}

TEST(OnnxNormalise, ConstantSubgraphsAreFolded) {
  // GeM's tail: Pow(Relu(x) + Mul(Constant 3, Constant 2), Reciprocal(p)) with p an initializer (2): OpenCV 4.6
  // cannot take Reciprocal of a constant nor a Mul of two constants. (The constant is added before the Pow: OpenCV
  // 4.6 fuses an Add after a Pow into the Power layer's shift, applied before the power.)
  testing::TempDir tmp;
  mw::OnnxGraph g;
  g.input_shape = {1, 2, 2, 2};
  g.initializers["p"] = {{1}, {2.0f}};
  g.nodes.push_back({"Relu", {"input"}, {"r"}, {}});
  g.nodes.push_back({"Reciprocal", {"p"}, {"inv_p"}, {}});
  g.nodes.push_back({"Constant", {}, {"three"}, {mw::real("value_float", 3.0f)}});
  g.nodes.push_back({"Constant", {}, {"two"}, {mw::real("value_float", 2.0f)}});
  g.nodes.push_back({"Mul", {"three", "two"}, {"six"}, {}});
  g.nodes.push_back({"Add", {"r", "six"}, {"r6"}, {}});
  g.nodes.push_back({"Pow", {"r6", "inv_p"}, {"out"}, {}});
  g.outputs = {"out"};
  mw::write_onnx(tmp.path() / "m.onnx", g);
  const OnnxNormalisation n = normalise_onnx(onnx_file_bytes(tmp.path() / "m.onnx"), "m.onnx");
  EXPECT_EQ(n.constants_folded, 4);  // Reciprocal, two Constants, Mul
  EXPECT_EQ(n.folded_ops, (std::vector<std::string>{"Reciprocal", "Constant", "Mul"}));
  const cv::Mat out = run_normalised(n.bytes);
  ASSERT_EQ(out.total(), 8u);
  for (int i = 0; i < 8; ++i) {
    const double x = -2.0 + 0.5 * i;
    EXPECT_NEAR(out.ptr<float>()[i], std::sqrt(std::max(0.0, x) + 6.0), 1e-5) << i;
  }
}

TEST(OnnxNormalise, NotAnOnnxFileIsOneLine) {
  const std::vector<std::uint8_t> junk = {0xff, 0xff, 0xff, 0x01};
  EXPECT_EQ(testing::error_of([&] { normalise_onnx(junk, "junk.onnx"); }),
            "junk.onnx: not an ONNX model (no ModelProto with a graph could be read)");
}

TEST(OnnxNormalise, ANodeOpenCvDoesNotSupportIsNamedWithItsOpAndTorchScriptSuggested) {
  testing::TempDir tmp;
  mw::OnnxGraph g;
  g.input_shape = {1, 2, 2, 2};
  g.nodes.push_back({"Identity", {"input"}, {"x1"}, {}});
  g.nodes.push_back({"Hardmax", {"x1"}, {"head"}, {mw::integer("axis", 1)}});
  g.outputs = {"head"};
  const auto file = tmp.path() / "m.onnx";
  mw::write_onnx(file, g);
  const std::string error = testing::error_of([&] { create_technique("cnn:model=" + file.string() + ",size=2x2"); });
  EXPECT_NE(error.find(file.string() + ": OpenCV "), std::string::npos) << error;
  // OpenCV names a node without a name after its op and index.
  EXPECT_NE(error.find("does not support node 'Hardmax_1' (op Hardmax:"), std::string::npos) << error;
  EXPECT_NE(error.find("removed 1 Identity"), std::string::npos) << error;
  EXPECT_NE(error.find("use torchscript:model=model.pt"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

TEST(OnnxNormalise, ImportErrorLineParsesOpenCvsNodeMessage) {
  const std::string line = onnx_import_error(
      "m.onnx",
      "OpenCV(4.6.0) onnx_importer.cpp:1040: error: (-2:Unspecified error) in function 'handleNode' > Node "
      "[Expand@ai.onnx]:(onnx_node!/Expand) parse error: OpenCV(4.6.0) onnx_importer.cpp:2531: error: (-2:Unspecified "
      "error) Could not be broadcast by axis: 2 in function 'parseExpand' > ",
      "removed 72 Identity");
  EXPECT_EQ(line.rfind("m.onnx: OpenCV " CV_VERSION " does not support node '/Expand' (op Expand: ", 0), 0u) << line;
  EXPECT_NE(line.find("(removed 72 Identity); for a PyTorch model"), std::string::npos) << line;
}

}  // namespace
}  // namespace vprbench::cnn
