// pool_model_output on hand-made outputs: which shapes each pooling takes, the token poolings' values worked by
// hand, and the one-line errors.
#include "vprbench/technique/torchscript/output_pooling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vprbench/testing/test_support.h"

namespace vprbench::torchscript {
namespace {

cv::Mat blob_of(std::vector<int> dims, std::vector<float> values) {
  cv::Mat m(static_cast<int>(dims.size()), dims.data(), CV_32F);
  std::copy(values.begin(), values.end(), m.ptr<float>());
  return m;
}

TEST(TorchOutputPooling, TokensClsMeanAndGemOfPatchTokens) {
  // (1, T=3, C=2): CLS (9, -9), patches (1, 2) and (3, 4).
  const cv::Mat out = blob_of({1, 3, 2}, {9, -9, 1, 2, 3, 4});
  const cnn::Pooling flatten;
  const cv::Mat cls = pool_model_output(out, flatten, parse_token_pooling("cls", 1, "t"), "m");
  EXPECT_EQ(cls.at<float>(0, 0), 9);
  EXPECT_EQ(cls.at<float>(0, 1), -9);
  const cv::Mat mean = pool_model_output(out, flatten, parse_token_pooling("mean", 1, "t"), "m");
  EXPECT_FLOAT_EQ(mean.at<float>(0, 0), 2);
  EXPECT_FLOAT_EQ(mean.at<float>(0, 1), 3);
  const cv::Mat all = pool_model_output(out, flatten, parse_token_pooling("mean", 0, "t"), "m");
  EXPECT_FLOAT_EQ(all.at<float>(0, 0), 13.0f / 3);
  const cv::Mat gem = pool_model_output(out, flatten, parse_token_pooling("gem:p=2", 1, "t"), "m");
  EXPECT_NEAR(gem.at<float>(0, 0), std::sqrt((1.0 + 9.0) / 2), 1e-6);
  EXPECT_NEAR(gem.at<float>(0, 1), std::sqrt((4.0 + 16.0) / 2), 1e-6);
}

TEST(TorchOutputPooling, MapsTakeTheCnnPoolingsAndVectorsPassThrough) {
  const cv::Mat map = blob_of({1, 2, 1, 2}, {1, 3, 5, 7});  // C = 2 channels of 2 positions
  cnn::Pooling gap;
  gap.kind = cnn::Pooling::Kind::kAverage;
  const cv::Mat pooled = pool_model_output(map, gap, {}, "m");
  EXPECT_FLOAT_EQ(pooled.at<float>(0, 0), 2);
  EXPECT_FLOAT_EQ(pooled.at<float>(0, 1), 6);
  const cv::Mat row = pool_model_output(blob_of({1, 3}, {1, 2, 3}), cnn::Pooling{}, {}, "m");
  ASSERT_EQ(row.total(), 3u);
  EXPECT_EQ(row.at<float>(0, 2), 3);
}

TEST(TorchOutputPooling, ShapesThePoolingCannotTakeAreOneLineErrors) {
  cnn::Pooling gem;
  gem.kind = cnn::Pooling::Kind::kGem;
  const TokenPooling cls = parse_token_pooling("cls", 1, "t");
  const cv::Mat tokens = blob_of({1, 3, 2}, {0, 0, 0, 0, 0, 0});
  const cv::Mat vector = blob_of({1, 4}, {0, 0, 0, 0});
  const cv::Mat batch = blob_of({2, 4}, {0, 0, 0, 0, 0, 0, 0, 0});
  const cv::Mat five = blob_of({1, 1, 1, 1, 1}, {0});
  auto error = [](auto fn) { return testing::error_of(fn); };
  EXPECT_EQ(error([&] { pool_model_output(tokens, {}, {}, "m.pt"); }),
            "m.pt: output (1, 3, 2) is (N, T, C) tokens: set tokens=cls, mean or gem");
  EXPECT_EQ(error([&] { pool_model_output(tokens, gem, cls, "m.pt"); }),
            "m.pt: output (1, 3, 2) is (N, T, C) tokens: they are pooled by tokens=cls, pool=gem:p=3 takes (1, C, H, "
            "W) maps (use pool=flatten)");
  EXPECT_EQ(error([&] { pool_model_output(vector, gem, {}, "m.pt"); }),
            "m.pt: output (1, 4) is already a vector: pool=gem:p=3 takes (1, C, H, W) maps (use pool=flatten)");
  EXPECT_EQ(error([&] { pool_model_output(vector, {}, cls, "m.pt"); }),
            "m.pt: output (1, 4): tokens=cls takes (1, T, C) token outputs (use tokens=none)");
  for (const cv::Mat& bad : {batch, five})
    EXPECT_NE(error([&] { pool_model_output(bad, {}, {}, "m.pt"); }).find("torchscript takes a batch of one"),
              std::string::npos);
  EXPECT_EQ(error([&] { pool_model_output(tokens, {}, parse_token_pooling("mean", 3, "t"), "m.pt"); }),
            "m.pt: output (1, 3, 2) has 3 tokens, none left after skip_tokens=3");
  EXPECT_EQ(error([] { parse_token_pooling("max", 1, "torchscript"); }),
            "torchscript: parameter 'tokens' must be none, cls, mean or gem[:p=P], got 'max'");
}

}  // namespace
}  // namespace vprbench::torchscript
