#include "vprbench/results/timing_record.h"

#include <cmath>

namespace vprbench::results {

const TimingRun* TimingDocument::find(const std::string& name, const std::string& spec) const {
  for (const auto& run : runs)
    if (run.technique == name) return &run;
  for (const auto& run : runs)
    if (!spec.empty() && run.spec == spec) return &run;
  return nullptr;
}

double modelled_retrieval_s(std::optional<double> encode_s, double match_s_per_pair, double z) {
  return encode_s.value_or(0.0) + z * match_s_per_pair;
}

std::optional<double> measured_retrieval_s(const TimingRun& run, double z) {
  const auto& p = run.points;
  if (p.empty() || !(z > 0)) return std::nullopt;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double zi = static_cast<double>(p[i].z);
    if (z == zi) return p[i].median_s;
    if (i + 1 == p.size() || z < zi) break;
    const double zj = static_cast<double>(p[i + 1].z);
    if (z > zj) continue;
    if (!(p[i].median_s > 0) || !(p[i + 1].median_s > 0)) return std::nullopt;
    // Straight in log-log: t = t_i (z / z_i)^slope.
    const double slope = std::log(p[i + 1].median_s / p[i].median_s) / std::log(zj / zi);
    return p[i].median_s * std::pow(z / zi, slope);
  }
  return std::nullopt;
}

}  // namespace vprbench::results
