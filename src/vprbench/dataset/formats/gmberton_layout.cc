// gmberton's layout (VPR-datasets-downloader, VPR-methods-evaluation): DIR/database/ and DIR/queries/ with
// images named @utm_east@utm_north@...; the ground truth is every database image within --positive-radius
// metres (25 by default, as there) of the query, in UTM.
#include "vprbench/dataset/formats/entries.h"
#include "vprbench/dataset/gmberton_names.h"
#include "vprbench/dataset/image_search.h"
#include "vprbench/dataset/radius_positives.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

std::vector<ImagePosition> gmberton_positions_of(const std::vector<fs::path>& images) {
  std::vector<ImagePosition> positions;
  positions.reserve(images.size());
  for (const auto& image : images) positions.push_back(position_of_gmberton_name(image));
  return positions;
}

void load_gmberton(const fs::path& dir, const DatasetLoadOptions& options, Dataset& dataset) {
  load_gmberton_folders(dir / "database", dir / "queries", options, dataset);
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

void load_gmberton_folders(const fs::path& database_dir, const fs::path& queries_dir, const DatasetLoadOptions& options,
                           Dataset& dataset) {
  dataset.ref_images = list_images_like_vpr_methods_evaluation(database_dir);
  dataset.query_images = list_images_like_vpr_methods_evaluation(queries_dir);
  DatasetPositions positions{gmberton_positions_of(dataset.query_images), gmberton_positions_of(dataset.ref_images)};
  // Names carry a heading field, but gmberton's own code ignores it: --heading-threshold is the GPS CSV's, and
  // the layout's flags refuse it here.
  fill_geo_ground_truth(dataset, std::move(positions), options.positive_radius_m.value_or(kGeoDefaultPositiveRadiusM),
                        options, "from the image names");
  dataset.num_refs = dataset.ref_images.size();
  dataset.num_queries = dataset.query_images.size();
}

DatasetLayout gmberton_layout() {
  return {"gmberton",
          "gmberton's VPR-methods-evaluation sets: UTM in the image names, positives within --positive-radius "
          "(25 m)",
          "database/ and queries/ with images named @utm_east@utm_north@...@.jpg (or <folder>_images_paths.txt)",
          looks_like_gmberton,
          load_gmberton,
          kGeoGroundTruthFlags};
}

}  // namespace vprbench
