#pragma once
// The matching of a technique that is only a descriptor shape: D values of float32 or float64 per image, matched by
// the dot product (the cosine of unit vectors, what a precomputed descriptor technique's cosine becomes once its
// descriptors are normalised). It has no encoder, so it is no technique: `vprbench timing --dims D --dtype T`
// times its match against maps of synthetic descriptors, for "a D-dim float32 technique" with no model behind it.
#include <cstddef>
#include <string>
#include <vector>

#include "vprbench/core/timing.h"
#include "vprbench/technique/image_technique.h"

namespace vprbench::analysis {

class DotProductMatch {
 public:
  // dtype: "float32" or "float64"; throws vprbench::Error naming --dims/--dtype otherwise.
  DotProductMatch(std::size_t dims, const std::string& dtype);
  std::string name() const;  // "dot4096-float32"
  std::string spec() const;  // "dims=4096,dtype=float32"
  // out_row[r] = query . refs[r] (cblas sdot / ddot), one row per descriptor.
  void match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row) const;

  std::size_t dims() const { return dims_; }
  int depth() const { return depth_; }

 private:
  std::size_t dims_;
  int depth_;  // CV_32F or CV_64F
};

}  // namespace vprbench::analysis
