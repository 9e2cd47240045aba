#include <cmath>

#include "vprbench/metrics/metrics.h"

namespace vprbench {

MetricValue compute_pcu(const MetricValue& accuracy, std::optional<double> encode_s,
                        std::optional<double> max_encode_s) {
  if (!accuracy.value)
    return MetricValue::undefined("accuracy undefined" +
                                  (accuracy.undefined_reason.empty() ? "" : ": " + accuracy.undefined_reason));
  if (!encode_s) return MetricValue::undefined("encoding time t_e unknown");
  if (!max_encode_s) return MetricValue::undefined("largest encoding time of the run unknown");
  if (!(*encode_s > 0) || !std::isfinite(*encode_s) || !std::isfinite(*max_encode_s) || *max_encode_s < *encode_s)
    return MetricValue::undefined("t_e must be finite and > 0, and no larger than the run's largest t_e");
  return MetricValue::of(*accuracy.value * std::log10(*max_encode_s / *encode_s + 9.0));
}

}  // namespace vprbench
