#pragma once
// A technique that is only a descriptor shape: D values of float32 or float64 per image, matched by the dot
// product (the cosine of unit vectors, what a precomputed descriptor technique's cosine becomes once its
// descriptors are normalised). It has no encoder: `vprbench timing --dims D --dtype T` times its match against
// maps of synthetic descriptors, for "a D-dim float32 technique" with no model behind it.
#include <cstddef>
#include <string>

#include "vprbench/technique/image_technique.h"

namespace vprbench::analysis {

class PlainDotTechnique : public ImageTechnique {
 public:
  // dtype: "float32" or "float64"; throws vprbench::Error naming --dims/--dtype otherwise.
  PlainDotTechnique(std::size_t dims, const std::string& dtype);
  std::string name() const override;                     // "dot4096-float32"
  std::string spec() const override;                     // "dims=4096,dtype=float32"
  Descriptor encode(const cv::Mat& bgr) const override;  // throws: there is no encoder
  // out_row[r] = query . refs[r] (cblas sdot / ddot), one row per descriptor.
  void match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                 Protocol protocol) const override;

  std::size_t dims() const { return dims_; }
  int depth() const { return depth_; }

 private:
  std::size_t dims_;
  int depth_;  // CV_32F or CV_64F
};

}  // namespace vprbench::analysis
