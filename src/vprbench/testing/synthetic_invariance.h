#pragma once
// An invariance document (invariance.json's data model) with made-up but plausible curves, for the report's
// tests, for demos and for screenshots, without running `vprbench invariance`. Nothing here is a measurement.
//
// Two variation sets ("corridor-variations" and "gardens variations", the second with a space so file names
// must be sanitised), each with three axes: "yaw" (deg, 0..45 in 16 steps), "exposure" (EV, -2..+2 in 9 steps)
// and "viewpoint" (position, 1..119, three arcs as in DTU Point Features). By construction:
//  - the first technique fails on every axis (it has a limit), the second never fails on yaw or exposure
//    (limit empty), the third fails on yaw and viewpoint only; later techniques repeat those three shapes,
//    a little wider each time;
//  - every same-place curve is exactly 1 at the keyframe's step (yaw 0, exposure 0 EV, viewpoint 1);
//  - in "gardens variations" the different-place image of the last viewpoint step is missing (scores 0; under
//    the vprbench protocol both scores of that step are 0, as in the original);
//  - under the vprbench protocol every axis carries the original's shoelace value.
// The summaries (area, margins, limit, shoelace) are computed here from the curves by their definitions
// (metrics/invariance.h), independently of metrics/.
#include <string>
#include <vector>

#include "vprbench/results/invariance_record.h"

namespace vprbench::testing {

struct SyntheticInvarianceOptions {
  std::string protocol = "vprbench";  // "standard": no shoelace values
  // One run per set and technique, in this order.
  std::vector<std::string> techniques{"HOG", "CoHOG", "NetVLAD"};
};

// "HOG", "CoHOG", "NetVLAD", then the other names of the paper, then "Technique11", ...
std::vector<std::string> synthetic_invariance_technique_names(int count);

results::InvarianceDocument synthetic_invariance_document(const SyntheticInvarianceOptions& options = {});

}  // namespace vprbench::testing
