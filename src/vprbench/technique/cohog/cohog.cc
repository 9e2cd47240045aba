#include "vprbench/technique/cohog/cohog.h"

#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/technique/cohog/matcher.h"
#include "vprbench/technique/cohog/regional_hog.h"
#include "vprbench/technique/entries.h"

namespace vprbench {

void CohogParams::check() const {
  auto fail = [](const std::string& what) { throw Error("cohog: " + what); };
  if (size < 8 || size > 8192) fail("parameter 'size' must be between 8 and 8192, got " + std::to_string(size));
  if (cell < 1 || size / cell < 2)
    fail("parameter 'cell' must leave at least 2 cells per side, got " + std::to_string(cell));
  if (bins < 1 || bins > 64 || 360 % bins != 0)
    fail("parameter 'bins' must divide 360 and be at most 64, got " + std::to_string(bins));
  if (!(threshold >= 0 && threshold <= 1)) fail("parameter 'et' must be between 0 and 1");
  if (entropy_size < 1 || entropy_size > 8192) fail("parameter 'entropy_size' must be between 1 and 8192");
  if (entropy_radius < 0 || entropy_radius > 50) fail("parameter 'entropy_radius' must be between 0 and 50");
}

CohogParams CohogParams::from_spec(SpecParams& params) {
  CohogParams p;
  p.size = params.get_int("size", p.size, "grey image resized to size x size (pixels)");
  p.cell = params.get_int("cell", p.cell, "HOG cell side (pixels); blocks are 2x2 cells");
  p.bins = params.get_int("bins", p.bins, "orientation bins over 360 degrees");
  p.threshold = params.get_double("et", p.threshold, "entropy threshold ET for keeping a region (0..1)");
  p.entropy_size = params.get_int("entropy_size", p.entropy_size, "side of the image the entropy map is computed on");
  p.entropy_radius = params.get_int("entropy_radius", p.entropy_radius, "disk radius of the entropy filter");
  params.reject_unknown();
  p.check();
  return p;
}

CohogTechnique::CohogTechnique(CohogParams params, std::string spec)
    : params_(params),
      spec_(std::move(spec)),
      goodness_(params.size, params.cell, params.blocks_per_side(), params.entropy_size, params.entropy_radius,
                params.threshold) {}

Descriptor CohogTechnique::encode(const cv::Mat& bgr) const {
  thread_local cv::Mat gray, resized, small;  // reused: see regional_hog.cc
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::resize(gray, resized, cv::Size(params_.size, params_.size), 0, 0, cv::INTER_LINEAR);
  Descriptor d;
  d.values = cohog::regional_hog(resized, params_.cell, params_.bins, &d.aux);
  // Entropy map: on the 8-bit image shrunk to entropy_size (bilinear, 8-bit rounding), in bits, then
  // stretched back to the HOG image's size (bilinear, float64) and thresholded per window; the screen decides
  // every window the exact path would, without the stretched image (region_goodness_screen.h).
  cv::resize(resized, small, cv::Size(params_.entropy_size, params_.entropy_size), 0, 0, cv::INTER_LINEAR);
  d.weights = goodness_.goodness(small);
  return d;
}

void CohogTechnique::match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                               Protocol /*one score under both*/) const {
  const std::vector<Descriptor> one{query};
  cohog::match_range(one, 0, 1, refs, out_row, refs.size());
}

void CohogTechnique::match_all(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs,
                               ScoreMatrix& out, int threads, Protocol /*one score under both*/,
                               Progress* progress) const {
  cohog::match_all_threads(queries, refs, out.values.data(), threads, progress);
}

void CohogTechnique::match_all_timing_rows(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs,
                                           ScoreMatrix& out, int threads, Protocol /*one score under both*/,
                                           Progress* progress, std::vector<double>& row_seconds) const {
  if (row_seconds.size() != queries.size()) throw Error("cohog: row_seconds must have one slot per query");
  cohog::match_all_threads(queries, refs, out.values.data(), threads, progress, row_seconds.data());
}

DescriptorInfo CohogTechnique::describe(const Descriptor& descriptor) const {
  DescriptorInfo info;
  info.dims = descriptor.values.total();
  info.bytes = descriptor.values.total() * descriptor.values.elemSize() +
               descriptor.weights.total() * descriptor.weights.elemSize();
  info.dtype = "float32";
  info.note = std::to_string(descriptor.values.rows) + " blocks x " + std::to_string(descriptor.values.cols) + " + " +
              std::to_string(descriptor.weights.total()) + " goodness weights";
  return info;
}

Descriptor CohogTechnique::to_float64(const Descriptor& descriptor) const {
  Descriptor d;
  descriptor.values.convertTo(d.values, CV_64F);
  descriptor.aux.convertTo(d.aux, CV_64F);  // the cell factors, for the shared-cell kernel in float64
  d.weights = descriptor.weights;
  return d;
}

TechniqueEntry cohog_entry() {
  return {"cohog", "CoHOG: entropy-rich regions, regional HOG, convolutional matching (VPR-Bench CoHOG_Python)",
          [](const TechniqueSpec&, SpecParams& params) -> std::unique_ptr<Technique> {
            const CohogParams p = CohogParams::from_spec(params);
            return std::make_unique<CohogTechnique>(p, params.canonical_spec());
          }};
}

}  // namespace vprbench
