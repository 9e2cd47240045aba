#pragma once
// RMF / TMF: correct matches a real-time system would still make when it can only take every k-th frame
// of the camera feed, against the total number of correct matches.
#include <cstddef>
#include <vector>

#include "vprbench/core/timing.h"
#include "vprbench/metrics/metrics.h"

namespace vprbench::metrics_detail {

struct RmfSummary {
  MetricValue rmf, tmf;
  std::size_t stride = 0;  // k: frames per retrieval (0 when rmf is undefined)
};

// vprbench: k = int(max(fps_in / fps_VPR, 1)), fps_VPR = 1 / (t_e + t_m Q), frames i with (i+1) % k == 0
// or i == 0. standard: k = max(1, ceil(fps_in (t_e + t_m R))), frames i with i % k == 0.
RmfSummary compute_rmf(const std::vector<bool>& correct, std::size_t num_refs, const TechniqueTiming& timing,
                       double incoming_fps, Protocol protocol);

}  // namespace vprbench::metrics_detail
