#pragma once
#include <string>

#include <opencv2/core.hpp>

namespace vprbench::cnn {

// How an 8-bit BGR image becomes the network's NCHW float32 input. The steps run in this order, which is
// the order of the original Python code for every technique:
//   1. equalize_y: YUV histogram equalisation of Y (AlexNet, CALC);
//   2. gray: cv2 BGR->GRAY (CALC);
//   3. resize to `size` with `interpolation`, on the 8-bit image (cv2.resize before the network, as
//      AlexNet/CALC/NetVLAD do) or on float values (caffe.io.Transformer, as AMOSNet/RegionVLAD do);
//   4. scale (x * scale), channel order (BGR or RGB), then (x - mean_c) / std_c per channel, then minus a
//      per-pixel mean image (AMOSNet's 3 x 256 x 256 mean, resized bilinearly to `size`, as Caffe does).
struct Preprocess {
  cv::Size size{224, 224};
  int interpolation = 1;      // cv::INTER_LINEAR; cv::INTER_CUBIC = 2
  bool resize_float = false;  // resize after converting to float (caffe.io.Transformer) instead of on uint8
  bool equalize_y = false;
  bool gray = false;
  bool rgb = false;  // feed channels as R, G, B (false: B, G, R as decoded)
  double scale = 1.0;
  cv::Scalar mean{0, 0, 0, 0};  // in the network's channel order, after scaling
  cv::Scalar std{1, 1, 1, 1};
  cv::Mat mean_image;  // optional: C x H x W float32 (any H x W; resized to `size`)

  int channels() const { return gray ? 1 : 3; }
  // The 1 x C x H x W float32 blob for one image.
  cv::Mat blob(const cv::Mat& bgr) const;
};

// "linear" / "cubic" / "area" / "nearest" -> cv::INTER_*; throws vprbench::Error naming `technique`.
int parse_interpolation(const std::string& name, const std::string& technique);
// "r,g,b" style triple (or one value for all channels) -> Scalar; throws vprbench::Error.
cv::Scalar parse_triple(const std::string& text, const std::string& key, const std::string& technique);

// Mean files: a .npy of shape (C, H, W) or (C,) (AMOSNet/HybridNet), or a Caffe .binaryproto BlobProto
// (Places365). Returns C x H x W float32 (a (C,) mean becomes C x 1 x 1). Throws vprbench::Error naming the file.
cv::Mat read_mean_file(const std::string& file);

}  // namespace vprbench::cnn
