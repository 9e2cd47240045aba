#include "vprbench/analysis/dot_product_match.h"

#include <cblas.h>

#include <opencv2/core.hpp>

#include "vprbench/core/error.h"

namespace vprbench::analysis {

DotProductMatch::DotProductMatch(std::size_t dims, const std::string& dtype) : dims_(dims) {
  if (dims == 0 || dims > (std::size_t{1} << 24))
    throw Error("--dims: must be between 1 and 16777216, got " + std::to_string(dims));
  if (dtype == "float32")
    depth_ = CV_32F;
  else if (dtype == "float64")
    depth_ = CV_64F;
  else
    throw Error("--dtype: must be float32 or float64, got '" + dtype + "'");
}

std::string DotProductMatch::name() const {
  std::string out = "dot";
  out.append(std::to_string(dims_)).append(depth_ == CV_32F ? "-float32" : "-float64");
  return out;
}

std::string DotProductMatch::spec() const {
  std::string out = "dims=";
  out.append(std::to_string(dims_)).append(",dtype=").append(depth_ == CV_32F ? "float32" : "float64");
  return out;
}

void DotProductMatch::match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row) const {
  const int n = static_cast<int>(dims_);
  if (query.values.total() != dims_ || query.values.depth() != depth_)
    throw Error(name() + ": query descriptor of the wrong size or type");
  if (depth_ == CV_32F) {
    const float* q = query.values.ptr<float>();
    for (std::size_t r = 0; r < refs.size(); ++r) out_row[r] = cblas_sdot(n, q, 1, refs[r].values.ptr<float>(), 1);
  } else {
    const double* q = query.values.ptr<double>();
    for (std::size_t r = 0; r < refs.size(); ++r) out_row[r] = cblas_ddot(n, q, 1, refs[r].values.ptr<double>(), 1);
  }
}

}  // namespace vprbench::analysis
