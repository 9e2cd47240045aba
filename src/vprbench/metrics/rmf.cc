#include "vprbench/metrics/rmf.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace vprbench::metrics_detail {

namespace {

// A stride past the last frame behaves like the last frame + 1; capping keeps the cast well defined.
std::size_t capped_stride(double k, std::size_t num_queries) {
  const double cap = static_cast<double>(num_queries) + 1.0;
  return static_cast<std::size_t>(std::min(k, cap));
}

}  // namespace

RmfSummary compute_rmf(const std::vector<bool>& correct, std::size_t num_refs, const TechniqueTiming& timing,
                       double incoming_fps, Protocol protocol) {
  RmfSummary s;
  s.tmf = MetricValue::of(static_cast<double>(std::count(correct.begin(), correct.end(), true)));
  const auto undefined = [&](const std::string& why) {
    s.rmf = MetricValue::undefined(why);
    return s;
  };
  if (!timing.encode_s_per_image) return undefined("encoding time t_e unknown");
  if (!timing.match_s_per_pair) return undefined("matching time t_m unknown");
  const double te = *timing.encode_s_per_image, tm = *timing.match_s_per_pair;
  if (!std::isfinite(te) || !std::isfinite(tm) || te < 0 || tm < 0)
    return undefined("t_e or t_m is negative or not finite");
  if (!(incoming_fps > 0) || !std::isfinite(incoming_fps)) return undefined("incoming frame rate must be > 0");

  const std::size_t q = correct.size();
  std::size_t rmf = 0;
  if (protocol == Protocol::kVprBench) {
    // The original searches a map of Q images (it uses the number of queries as the map size).
    const double cost = te + tm * static_cast<double>(q);
    if (cost == 0) return undefined("t_e + t_m Q is 0: fps_VPR is infinite (the original divides by zero)");
    const double fps_vpr = 1.0 / cost;
    s.stride = std::max<std::size_t>(capped_stride(std::max(incoming_fps / fps_vpr, 1.0), q), 1);
    for (std::size_t i = 0; i < q; ++i)
      if (((i + 1) % s.stride == 0 || i == 0) && correct[i]) ++rmf;
  } else {
    // The system takes frame 0, is busy for t_e + t_m R seconds, then takes the first frame that arrives
    // once it is free: every ceil(fps_in * cost)-th frame. The tolerance keeps an exact 2.0 from rounding to 3.
    const double frames_busy = incoming_fps * (te + tm * static_cast<double>(num_refs));
    s.stride = std::max<std::size_t>(capped_stride(std::ceil(frames_busy - 1e-9), q), 1);
    for (std::size_t i = 0; i < q; i += s.stride)
      if (correct[i]) ++rmf;
  }
  s.rmf = MetricValue::of(static_cast<double>(rmf));
  return s;
}

}  // namespace vprbench::metrics_detail
