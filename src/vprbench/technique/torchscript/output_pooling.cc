#include "vprbench/technique/torchscript/output_pooling.h"

#include <algorithm>
#include <cmath>

#include "vprbench/core/error.h"

namespace vprbench::torchscript {

std::string TokenPooling::name() const {
  switch (kind) {
    case Kind::kNone:
      return "none";
    case Kind::kCls:
      return "cls";
    case Kind::kMean:
      return "mean";
    case Kind::kGem: {
      cnn::Pooling gem;
      gem.kind = cnn::Pooling::Kind::kGem;
      gem.p = p;
      return gem.name();
    }
  }
  return "?";
}

TokenPooling parse_token_pooling(const std::string& text, int skip, const std::string& technique) {
  TokenPooling tokens;
  tokens.skip = skip;
  if (skip < 0) throw Error(technique + ": parameter 'skip_tokens' must be 0 or more, got " + std::to_string(skip));
  if (text.empty() || text == "none") return tokens;
  if (text == "cls") {
    tokens.kind = TokenPooling::Kind::kCls;
  } else if (text == "mean") {
    tokens.kind = TokenPooling::Kind::kMean;
  } else if (text.rfind("gem", 0) == 0) {
    // The GeM syntax and checks of pool=.
    const cnn::Pooling gem = cnn::parse_pooling(text, technique);
    if (gem.kind != cnn::Pooling::Kind::kGem) throw Error(technique + ": tokens: unknown '" + text + "'");
    tokens.kind = TokenPooling::Kind::kGem;
    tokens.p = gem.p;
  } else {
    throw Error(technique + ": parameter 'tokens' must be none, cls, mean or gem[:p=P], got '" + text + "'");
  }
  return tokens;
}

std::string shape_text(const cv::Mat& blob) {
  std::string text = "(";
  for (int i = 0; i < blob.dims; ++i) text += (i ? ", " : "") + std::to_string(blob.size[i]);
  return text + ")";
}

namespace {
cv::Mat torch_pool_tokens(const cv::Mat& output, const TokenPooling& tokens, const std::string& where) {
  const int t = output.size[1], c = output.size[2];
  const float* values = output.ptr<float>();
  if (tokens.kind == TokenPooling::Kind::kCls) return cv::Mat(1, c, CV_32F, const_cast<float*>(values)).clone();
  if (tokens.skip >= t)
    throw Error(where + " has " + std::to_string(t) +
                " tokens, none left after skip_tokens=" + std::to_string(tokens.skip));
  // Patch tokens as a C x N map, the layout the cnn: poolings take.
  const cv::Mat patches(t - tokens.skip, c, CV_32F,
                        const_cast<float*>(values + static_cast<std::size_t>(tokens.skip) * c));
  const cv::Mat cxn = patches.t();
  return tokens.kind == TokenPooling::Kind::kMean ? cnn::pool_average(cxn) : cnn::pool_gem(cxn, tokens.p);
}
}  // namespace

cv::Mat pool_model_output(const cv::Mat& output, const cnn::Pooling& pooling, const TokenPooling& tokens,
                          const std::string& model) {
  const std::string where = model + ": output " + shape_text(output);
  const bool flat_pool = pooling.kind == cnn::Pooling::Kind::kFlatten;
  if (output.dims < 2 || output.dims > 4 || output.size[0] != 1)
    throw Error(where + ": torchscript takes a batch of one as (1, D), (1, T, C) with tokens=, or (1, C, H, W)");
  if (output.dims == 3) {
    if (tokens.kind == TokenPooling::Kind::kNone)
      throw Error(where + " is (N, T, C) tokens: set tokens=cls, mean or gem");
    if (!flat_pool)
      throw Error(where + " is (N, T, C) tokens: they are pooled by tokens=" + tokens.name() +
                  ", pool=" + pooling.name() + " takes (1, C, H, W) maps (use pool=flatten)");
    return torch_pool_tokens(output, tokens, where);
  }
  if (tokens.kind != TokenPooling::Kind::kNone)
    throw Error(where + ": tokens=" + tokens.name() + " takes (1, T, C) token outputs (use tokens=none)");
  if (output.dims == 2) {
    if (!flat_pool)
      throw Error(where + " is already a vector: pool=" + pooling.name() +
                  " takes (1, C, H, W) maps (use pool=flatten)");
    return output.reshape(1, 1).clone();
  }
  return pooling.apply(output);
}

}  // namespace vprbench::torchscript
