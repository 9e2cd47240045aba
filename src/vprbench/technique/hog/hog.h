#pragma once
#include <string>
#include <vector>

#include <opencv2/objdetect.hpp>

#include "vprbench/technique/hog/fast_hog.h"
#include "vprbench/technique/image_technique.h"
#include "vprbench/technique/registry.h"

namespace vprbench {

// The HOG technique of VPR-Bench (HOG_VPR.py): the BGR image resized (bilinear, aspect ignored) to
// size x size and described by one OpenCV HOGDescriptor window over it; cosine similarity in float64.
// Defaults are the original code's (35,721 float32 values); the paper's text says block 32, which with
// stride 16 gives its 34,596 dims (`hog:block=32,stride=16`).
struct HogParams {
  int size = 512;  // resize target and HOG window, in pixels
  int block = 16;  // block side
  int stride = 8;  // block stride
  int cell = 16;   // cell side
  int bins = 9;    // orientation bins (unsigned gradients, OpenCV default)
  // Reads every parameter from the spec (with the defaults above) and checks they fit together.
  static HogParams from_spec(SpecParams& params);
  void check() const;  // throws vprbench::Error naming the bad parameter
  std::size_t dims() const;
};

class HogTechnique : public ImageTechnique {
 public:
  HogTechnique(HogParams params, std::string spec);
  std::string name() const override { return "hog"; }
  std::string spec() const override { return spec_; }

  Descriptor encode(const cv::Mat& bgr) const override;
  void match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                 Protocol protocol) const override;
  // One GEMM of L2-normalised float64 descriptors (tiled so that very large maps fit in memory).
  void match_all(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs, ScoreMatrix& out,
                 int threads, Protocol protocol, Progress* progress) const override;
  Descriptor to_float64(const Descriptor& descriptor) const override;

 private:
  HogParams params_;
  std::string spec_;
  FastHog fast_;           // computes encode's descriptor where it supports the shape with its AVX-512 code
  cv::HOGDescriptor hog_;  // OpenCV's own: the fallback elsewhere, and the oracle of fast_hog_test
};

// Cosine similarity of a float32 or float64 descriptor pair, accumulated in float64 (what the original's
// astype('float64') + np.dot gives); also used by the tests as a second opinion on match_all.
double hog_cosine(const cv::Mat& a, const cv::Mat& b);

TechniqueEntry hog_entry();

}  // namespace vprbench
