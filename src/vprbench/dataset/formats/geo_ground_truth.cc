// What the geo-tagged layouts (gmberton, gps-csv, dbstruct-mat, msls) share: positives within a radius in UTM,
// the soft band of --soft-radius beyond them, and the positions kept on the Dataset.
#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/dataset/formats/entries.h"
#include "vprbench/dataset/radius_positives.h"

namespace vprbench {

void check_soft_radius(double soft_radius_m, double positive_radius_m) {
  if (!(soft_radius_m > positive_radius_m))
    throw Error("--soft-radius: " + number_text(soft_radius_m) + " m must be more than the positive radius (" +
                number_text(positive_radius_m) + " m)");
}

void fill_geo_ground_truth(Dataset& dataset, DatasetPositions positions, double positive_radius_m,
                           const DatasetLoadOptions& options, const std::string& what) {
  if (options.soft_tolerance_frames)
    throw Error("--soft-tolerance: " + what + " is a geo-tagged set: use --soft-radius METRES");
  const auto refs = planar_points_of(positions.refs);
  const auto queries = planar_points_of(positions.queries);
  dataset.ground_truth.refs = refs_within_radius(refs, queries, positive_radius_m, options.heading_threshold_deg);
  dataset.ground_truth.soft_refs.clear();
  if (options.soft_radius_m) {
    check_soft_radius(*options.soft_radius_m, positive_radius_m);
    dataset.ground_truth.soft_refs =
        refs_beyond(refs_within_radius(refs, queries, *options.soft_radius_m, options.heading_threshold_deg),
                    dataset.ground_truth.refs);
  }
  dataset.positions = std::move(positions);
}

}  // namespace vprbench
