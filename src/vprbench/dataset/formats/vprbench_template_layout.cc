// VPR-Bench's template: DIR/query/<i>.<ext>, DIR/ref/<j>.<ext> and a ground-truth file. Ground-truth rows
// are matched to query images by position, so images are ordered by the integer in their names.
#include "vprbench/core/error.h"
#include "vprbench/dataset/formats/entries.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

// A folder with query/ or ref/ is this layout, or a broken copy of it that load() names the fault of:
// whatever the entry is (a file, a dangling link, a link loop), so that a `query` file is reported as
// not a folder rather than as missing.
// Both folders without a ground-truth file are frame-aligned traversals (frame_aligned_layout.cc); a query/
// folder holding postprocessed.csv is an MSLS city (msls_layout.cc).
bool has_an_image_folder(const fs::path& dir) {
  std::error_code ec;  // a query/ that cannot be opened is the template's to report, not an MSLS city
  if (fs::is_regular_file(dir / "query" / "postprocessed.csv", ec)) return false;
  const bool query = entry_exists(dir / "query"), ref = entry_exists(dir / "ref");
  if (query && ref && ground_truth_file_in(dir).empty()) return false;
  return query || ref;
}

void load_template(const fs::path& dir, const DatasetLoadOptions& options, Dataset& dataset) {
  const auto query_dir = dir / "query";
  const auto ref_dir = dir / "ref";
  const bool has_query_dir = entry_exists(query_dir);
  const bool has_ref_dir = entry_exists(ref_dir);
  if (has_query_dir) dataset.query_images = list_images_by_index(query_dir);
  if (has_ref_dir) dataset.ref_images = list_images_by_index(ref_dir);
  if (has_query_dir && dataset.query_images.empty())
    throw Error(query_dir.string() + ": query folder has no images (jpg, jpeg, png, bmp)");
  if (has_ref_dir && dataset.ref_images.empty())
    throw Error(ref_dir.string() + ": ref folder has no images (jpg, jpeg, png, bmp)");
  if (has_query_dir != has_ref_dir)
    throw Error(dir.string() + ": has a " + (has_query_dir ? "query/" : "ref/") + " folder but no " +
                (has_query_dir ? "ref/" : "query/") + " folder");

  // Both folders hold images from here on, so the map size is known: no hint is needed.
  dataset.num_refs = dataset.ref_images.size();
  const auto gt_file = load_dataset_ground_truth(dataset);
  if (dataset.query_images.size() != dataset.num_queries)
    throw Error(gt_file.string() + ": ground truth has " + std::to_string(dataset.num_queries) + " queries but " +
                query_dir.string() + " has " + std::to_string(dataset.query_images.size()) + " images");
  fill_soft_tolerance(dataset, options);
}

}  // namespace

DatasetLayout vprbench_template_layout() {
  return {"vprbench-template",
          "VPR-Bench's template: images named by integer (any zero padding), matched to ground-truth rows by position",
          "query/<i>.<ext> and ref/<j>.<ext> (jpg, jpeg, png, bmp) beside a ground-truth file",
          has_an_image_folder,
          load_template,
          {GroundTruthFlag::kSoftTolerance}};
}

}  // namespace vprbench
