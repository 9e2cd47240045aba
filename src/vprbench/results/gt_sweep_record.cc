#include "vprbench/results/gt_sweep_record.h"

namespace vprbench::results {

std::string GtSweepLevel::tolerance_text() const { return tolerance ? std::to_string(*tolerance) : "given"; }

const GtSweepOrientation* GtSweepDocument::find(const std::string& orientation) const {
  for (const auto& o : orientations)
    if (o.name == orientation) return &o;
  return nullptr;
}

}  // namespace vprbench::results
