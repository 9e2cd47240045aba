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
                           const DatasetLoadOptions& options, const std::string& source) {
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
  if (!source.empty()) {
    std::string note = "ground truth built by the " + dataset.layout + " layout: refs within " +
                       number_text(positive_radius_m) + " m of the query in UTM (" + source + ")";
    if (options.heading_threshold_deg)
      note += ", heading within " + number_text(*options.heading_threshold_deg) + " degrees";
    if (options.soft_radius_m) note += "; soft ground truth within " + number_text(*options.soft_radius_m) + " m";
    dataset.ground_truth_notes.push_back(std::move(note));
  } else if (options.soft_radius_m) {
    dataset.ground_truth_notes.push_back("soft ground truth (" + dataset.layout +
                                         "): refs beyond the positives but within " +
                                         number_text(*options.soft_radius_m) + " m of the query count neither way");
  }
}

void fill_soft_tolerance(Dataset& dataset, const DatasetLoadOptions& options) {
  if (!options.soft_tolerance_frames || dataset.num_refs == 0) return;
  const std::size_t k = *options.soft_tolerance_frames, refs = dataset.num_refs;
  std::vector<std::vector<int>> window(dataset.ground_truth.refs.size());
  for (std::size_t q = 0; q < window.size(); ++q)
    for (std::size_t r = q > k ? q - k : 0; r < refs && r <= q + k; ++r) window[q].push_back(static_cast<int>(r));
  dataset.ground_truth.soft_refs = refs_beyond(window, dataset.ground_truth.refs);
  dataset.ground_truth_notes.push_back("soft ground truth within " + std::to_string(k) +
                                       " frames (--soft-tolerance): refs r with |r - q| <= " + std::to_string(k) +
                                       " that are not positives of query q count neither way");
}

}  // namespace vprbench
