// gmberton's layout (VPR-datasets-downloader, VPR-methods-evaluation): DIR/database/ and DIR/queries/ with
// images named @utm_east@utm_north@...; the ground truth is every database image within --positive-radius
// metres (25 by default, as there) of the query, in UTM.
#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/dataset/formats/entries.h"
#include "vprbench/dataset/gmberton_names.h"
#include "vprbench/dataset/image_search.h"
#include "vprbench/dataset/radius_positives.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

std::vector<PlanarPoint> gmberton_points_of(const std::vector<fs::path>& images) {
  std::vector<PlanarPoint> points;
  points.reserve(images.size());
  for (const auto& image : images) points.push_back(utm_of_gmberton_name(image));
  return points;
}

void load_gmberton(const fs::path& dir, const DatasetLoadOptions& options, Dataset& dataset) {
  dataset.ref_images = list_images_like_vpr_methods_evaluation(dir / "database");
  dataset.query_images = list_images_like_vpr_methods_evaluation(dir / "queries");
  const auto refs = gmberton_points_of(dataset.ref_images);
  const auto queries = gmberton_points_of(dataset.query_images);
  const double radius = options.positive_radius_m.value_or(kGeoDefaultPositiveRadiusM);
  dataset.ground_truth.refs = refs_within_radius(refs, queries, radius);
  if (options.soft_radius_m) {
    check_soft_radius(*options.soft_radius_m, radius);
    dataset.ground_truth.soft_refs =
        refs_beyond(refs_within_radius(refs, queries, *options.soft_radius_m), dataset.ground_truth.refs);
  }
  if (options.soft_tolerance_frames)
    throw Error("--soft-tolerance: " + dir.string() + " is a gmberton (geo-tagged) set: use --soft-radius METRES");
  dataset.num_refs = dataset.ref_images.size();
  dataset.num_queries = dataset.query_images.size();
}

bool looks_like_gmberton(const fs::path& dir) {
  if (!entry_exists(dir / "database") || !entry_exists(dir / "queries") || has_gps_csv_files(dir) ||
      has_dbstruct_mat(dir))
    return false;
  // Frame-aligned traversals use the same folder names; gmberton's names start with '@'. A folder without
  // images is left to this layout, whose loader says what is missing.
  const fs::path first = first_image_name_in(dir / "database");
  return first.empty() || first.filename().string().rfind('@', 0) == 0;
}

}  // namespace

void check_soft_radius(double soft_radius_m, double positive_radius_m) {
  if (!(soft_radius_m > positive_radius_m))
    throw Error("--soft-radius: " + number_text(soft_radius_m) + " m must be more than the positive radius (" +
                number_text(positive_radius_m) + " m)");
}

DatasetLayout gmberton_layout() {
  return {"gmberton",
          "gmberton's VPR-methods-evaluation sets: UTM in the image names, positives within --positive-radius "
          "(25 m)",
          "database/ and queries/ with images named @utm_east@utm_north@...@.jpg (or <folder>_images_paths.txt)",
          looks_like_gmberton, load_gmberton};
}

}  // namespace vprbench
