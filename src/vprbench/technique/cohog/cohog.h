#pragma once
#include <string>
#include <vector>

#include "vprbench/technique/cohog/region_goodness_screen.h"
#include "vprbench/technique/image_technique.h"
#include "vprbench/technique/registry.h"

namespace vprbench {

// CoHOG (Zaffar et al., RA-L 2020) as VPR-Bench runs it (VPR_Techniques/CoHOG_Python): entropy-rich
// regions described by regional HOG, matched convolutionally. Defaults are the original's.
struct CohogParams {
  int size = 512;          // grey image resized to size x size (bilinear)
  int cell = 16;           // HOG cell side; blocks are 2 x 2 cells at a stride of one cell
  int bins = 8;            // orientation bins over 0..360 degrees
  double threshold = 0.4;  // ET: a block is kept when its mean entropy / 8 bits is >= this
  int entropy_size = 100;  // the entropy map is computed on the grey image resized to this
  int entropy_radius = 5;  // disk footprint of the rank entropy filter
  static CohogParams from_spec(SpecParams& params);
  void check() const;  // throws vprbench::Error naming the bad parameter
  int blocks_per_side() const { return size / cell - 1; }
};

class CohogTechnique : public ImageTechnique {
 public:
  CohogTechnique(CohogParams params, std::string spec);
  std::string name() const override { return "cohog"; }
  std::string spec() const override { return spec_; }

  // values: blocks x 4*bins CV_32F (L2-normalised regional HOG); weights: 1 x blocks CV_32F goodness.
  Descriptor encode(const cv::Mat& bgr) const override;
  void match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                 Protocol protocol) const override;
  void match_all(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs, ScoreMatrix& out,
                 int threads, Protocol protocol, Progress* progress) const override;
  // The shared-cell kernel matches one query at a time against every ref: those rows are timed.
  void match_all_timing_rows(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs,
                             ScoreMatrix& out, int threads, Protocol protocol, Progress* progress,
                             std::vector<double>& row_seconds) const override;
  bool times_rows_in_match_all() const override { return true; }
  DescriptorInfo describe(const Descriptor& descriptor) const override;
  Descriptor to_float64(const Descriptor& descriptor) const override;

 private:
  CohogParams params_;
  std::string spec_;
  cohog::RegionGoodnessScreen goodness_;
};

TechniqueEntry cohog_entry();

}  // namespace vprbench
