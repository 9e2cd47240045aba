// Frame-aligned traversals (Nordland-style): two folders of equally many frames, frame i of the queries
// taken at the place of frame i of the database; query i's positives are refs i-k..i+k (--frame-tolerance k,
// required: the folder cannot say it).
#include <algorithm>

#include "vprbench/core/error.h"
#include "vprbench/dataset/formats/entries.h"
#include "vprbench/dataset/image_search.h"
#include "vprbench/dataset/radius_positives.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

struct FrameFolders {
  fs::path refs, queries;
};

// database/ + queries/ whose names are not gmberton's (those start with '@'), or ref/ + query/ without a
// ground-truth file (with one, they are the VPR-Bench template).
std::optional<FrameFolders> frame_folders_of(const fs::path& dir) {
  if (has_gps_csv_files(dir) || has_dbstruct_mat(dir)) return std::nullopt;
  if (entry_exists(dir / "database") && entry_exists(dir / "queries")) {
    const fs::path first = first_image_name_in(dir / "database");
    if (!first.empty() && first.filename().string().rfind('@', 0) != 0)
      return FrameFolders{dir / "database", dir / "queries"};
    return std::nullopt;
  }
  if (entry_exists(dir / "ref") && entry_exists(dir / "query") && ground_truth_file_in(dir).empty())
    return FrameFolders{dir / "ref", dir / "query"};
  return std::nullopt;
}

// Rows i-k..i+k clipped to the map.
std::vector<std::vector<int>> frame_window_refs(std::size_t n, std::size_t k) {
  std::vector<std::vector<int>> out(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i > k ? i - k : 0; j <= std::min(n - 1, i + k); ++j) out[i].push_back(static_cast<int>(j));
  return out;
}

void load_frame_aligned(const fs::path& dir, const DatasetLoadOptions& options, Dataset& dataset) {
  auto folders = frame_folders_of(dir);
  if (!folders) {  // forced with --format on a folder that is not one
    if (entry_exists(dir / "database") || entry_exists(dir / "queries"))
      folders = FrameFolders{dir / "database", dir / "queries"};
    else
      folders = FrameFolders{dir / "ref", dir / "query"};
  }
  if (!options.frame_tolerance)
    throw Error(dir.string() + ": " + folders->refs.filename().string() + "/ and " +
                folders->queries.filename().string() +
                "/ with no ground-truth file read as frame-aligned traversals, which need --frame-tolerance K "
                "(query i matches refs i-K..i+K); a VPR-Bench template needs its ground-truth file (" +
                ground_truth_file_names_phrase() + "), a gmberton set images named @utm_east@utm_north@...");
  dataset.ref_images = list_images_in_frame_order(folders->refs);
  dataset.query_images = list_images_in_frame_order(folders->queries);
  if (dataset.ref_images.size() != dataset.query_images.size())
    throw Error(dir.string() + ": frame-aligned traversals must have as many frames on each side: " +
                folders->refs.string() + " has " + std::to_string(dataset.ref_images.size()) + ", " +
                folders->queries.string() + " has " + std::to_string(dataset.query_images.size()));
  const std::size_t n = dataset.ref_images.size(), k = *options.frame_tolerance;
  dataset.ground_truth.refs = frame_window_refs(n, k);
  if (options.soft_tolerance_frames && *options.soft_tolerance_frames <= k)
    throw Error("--soft-tolerance: " + std::to_string(*options.soft_tolerance_frames) +
                " frames must be more than --frame-tolerance (" + std::to_string(k) + ")");
  dataset.num_refs = n;
  dataset.num_queries = n;
  dataset.ground_truth_notes.push_back("ground truth built by the frame-aligned layout: query i matches refs i-" +
                                       std::to_string(k) + "..i+" + std::to_string(k));
  fill_soft_tolerance(dataset, options);
}

bool looks_frame_aligned(const fs::path& dir) { return frame_folders_of(dir).has_value(); }

}  // namespace

DatasetLayout frame_aligned_layout() {
  return {"frame-aligned",
          "two traversals of equally many frames (Nordland-style): query i matches refs i-K..i+K (--frame-tolerance "
          "K)",
          "database/ and queries/ (names not starting with '@'), or ref/ and query/ without a ground-truth file",
          looks_frame_aligned,
          load_frame_aligned,
          {GroundTruthFlag::kFrameTolerance, GroundTruthFlag::kSoftTolerance}};
}

}  // namespace vprbench
