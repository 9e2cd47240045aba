#include "vprbench/cli/dataset_flags.h"

#include <cmath>

#include "vprbench/core/error.h"

namespace vprbench::cli {

DatasetLoadOptions DatasetFlags::options() const {
  DatasetLoadOptions out;
  out.format = format;
  out.msls_subset = msls_subset;
  const auto positive = [](double v, const char* flag) {
    if (!(v > 0) || !std::isfinite(v))
      throw Error(std::string(flag).append(": expected a positive number of metres, got ").append(std::to_string(v)));
    return v;
  };
  if (positive_radius_option && positive_radius_option->count())
    out.positive_radius_m = positive(positive_radius, "--positive-radius");
  if (soft_radius_option && soft_radius_option->count()) out.soft_radius_m = positive(soft_radius, "--soft-radius");
  if (out.soft_radius_m && out.positive_radius_m && *out.soft_radius_m < *out.positive_radius_m)
    throw Error("--soft-radius: must be at least --positive-radius (the soft band lies beyond the positives)");
  if (heading_option && heading_option->count()) {
    if (!(heading_threshold > 0 && heading_threshold <= 180))
      throw Error("--heading-threshold: expected degrees in (0, 180], got " + std::to_string(heading_threshold));
    out.heading_threshold_deg = heading_threshold;
  }
  if (frame_tolerance_option && frame_tolerance_option->count()) out.frame_tolerance = frame_tolerance;
  if (soft_tolerance_option && soft_tolerance_option->count()) out.soft_tolerance_frames = soft_tolerance;
  if (out.soft_tolerance_frames && out.frame_tolerance && *out.soft_tolerance_frames < *out.frame_tolerance)
    throw Error("--soft-tolerance: must be at least --frame-tolerance");
  return out;
}

void add_dataset_flags(CLI::App* sub, const std::shared_ptr<DatasetFlags>& flags) {
  sub->add_option("--format", flags->format,
                  "read every --dataset with this layout instead of detecting it (`vprbench formats` lists them)");
  flags->positive_radius_option = sub->add_option(
      "--positive-radius", flags->positive_radius,
      "geo-tagged datasets: a reference within this many metres of a query is a positive (default 25, or the "
      "dbStruct's posDistThr)");
  flags->soft_radius_option =
      sub->add_option("--soft-radius", flags->soft_radius,
                      "soft ground truth: references within this wider radius (metres) count neither as correct "
                      "nor as wrong");
  flags->frame_tolerance_option =
      sub->add_option("--frame-tolerance", flags->frame_tolerance,
                      "frame-aligned traversals: query i's positives are references i-k..i+k");
  flags->soft_tolerance_option = sub->add_option(
      "--soft-tolerance", flags->soft_tolerance,
      "soft ground truth of a frame-aligned traversal: references within this wider tolerance count neither way");
  flags->heading_option =
      sub->add_option("--heading-threshold", flags->heading_threshold,
                      "GPS CSV with headings: a positive must also face within this many degrees of the query");
  sub->add_option("--msls-subset", flags->msls_subset,
                  "MSLS: keep only these queries: all (default), night, day, sideways, forward, backward");
}

}  // namespace vprbench::cli
