#pragma once
#include <string>

#include <opencv2/core.hpp>

#include "vprbench/technique/cnn/pooling.h"

namespace vprbench::torchscript {

// How a (1, T, C) token output (a ViT backbone's) becomes one C-d row: the CLS token (token 0), or the mean or
// GeM of the patch tokens (tokens skip..T-1; skip = 1 leaves out CLS, more leaves out register tokens too).
struct TokenPooling {
  enum class Kind { kNone, kCls, kMean, kGem };
  Kind kind = Kind::kNone;
  double p = 3.0;  // GeM exponent
  int skip = 1;

  std::string name() const;
};

// "" / "none", "cls", "mean", "gem" or "gem:p=P". Throws vprbench::Error naming `technique`.
TokenPooling parse_token_pooling(const std::string& text, int skip, const std::string& technique);

// "(1, 197, 768)".
std::string shape_text(const cv::Mat& blob);

// The model output -> 1 x D float32 row:
//   (1, C, H, W): `pooling` (the cnn: poolings); tokens must be none;
//   (1, T, C):    `tokens` (required); pooling must be flatten;
//   (1, D):       already a vector: pooling flatten, tokens none.
// Anything else (another batch size, another rank, a pooling that the shape cannot take) throws
// vprbench::Error "<model>: output (shape) ...: <what to set>" on one line.
cv::Mat pool_model_output(const cv::Mat& output, const cnn::Pooling& pooling, const TokenPooling& tokens,
                          const std::string& model);

}  // namespace vprbench::torchscript
