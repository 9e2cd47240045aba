// NetVLAD's dbStruct .mat (Pittsburgh 30k/250k, Tokyo 24/7): DIR holds one .mat whose `dbStruct` lists the
// database and query images with their UTM positions; a ref is a positive of a query within posDistThr
// metres (--positive-radius overrides it). Images are optional: without them the folder serves precomputed
// techniques, with the map size known from the file.
#include <algorithm>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dbstruct_mat.h"
#include "vprbench/dataset/formats/entries.h"
#include "vprbench/dataset/radius_positives.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> dbstruct_mat_files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".mat") files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool dbstruct_is_folder(const fs::path& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}

// The folder the names of one side are relative to: the first of `candidates` (under dir) that is a folder,
// else dir itself.
fs::path dbstruct_image_root(const fs::path& dir, std::initializer_list<const char*> candidates) {
  for (const char* name : candidates)
    if (dbstruct_is_folder(dir / name)) return dir / name;
  return dir;
}

bool dbstruct_is_file(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::vector<fs::path> dbstruct_resolve(const fs::path& root, const std::vector<std::string>& names) {
  std::vector<fs::path> paths;
  paths.reserve(names.size());
  for (const auto& name : names) paths.push_back(root / name);
  return paths;
}

void load_dbstruct_mat(const fs::path& dir, const DatasetLoadOptions& options, Dataset& dataset) {
  const auto files = dbstruct_mat_files_in(dir);
  if (files.empty()) throw Error(dir.string() + ": has no .mat file (a NetVLAD dbStruct such as pitts30k_test.mat)");
  if (files.size() > 1) {
    std::string names;
    for (const auto& f : files) names.append(names.empty() ? "" : ", ").append(f.filename().string());
    throw Error(dir.string() + ": has " + std::to_string(files.size()) + " .mat files (" + names +
                "); a dbStruct dataset folder holds exactly one (make a folder per split, with links to the images)");
  }
  const fs::path& file = files.front();
  const DbStruct db = read_dbstruct_mat(file);
  if (db.db_images.empty()) throw Error(file.string() + ": dbStruct.dbImage is empty (no database images)");
  if (db.q_images.empty()) throw Error(file.string() + ": dbStruct.qImage is empty (no query images)");
  const std::optional<double> radius = options.positive_radius_m ? options.positive_radius_m : db.pos_dist_thr;
  if (!radius) throw Error(file.string() + ": dbStruct has no field posDistThr (give --positive-radius METRES)");

  // dbImage names are relative to the database root and qImage names to the query root, as in NetVLAD's
  // code (Pittsburgh's queries sit in queries_real/); both sides fall back to DIR itself.
  const fs::path db_root = dbstruct_image_root(dir, {"database"});
  const fs::path q_root = dbstruct_image_root(dir, {"queries", "queries_real"});
  auto refs = dbstruct_resolve(db_root, db.db_images);
  auto queries = dbstruct_resolve(q_root, db.q_images);
  // Images are all there or all absent (ground truth for precomputed techniques); a partial copy is an error.
  const bool have_refs = dbstruct_is_file(refs.front()), have_queries = dbstruct_is_file(queries.front());
  if (have_refs || have_queries) {
    for (const auto* side : {&refs, &queries})
      for (const auto& path : *side)
        if (!dbstruct_is_file(path))
          throw Error(path.string() + ": image listed in " + file.filename().string() +
                      " not found (dbImage names are read under DIR/database/ or DIR, qImage names under "
                      "DIR/queries/, DIR/queries_real/ or DIR)");
    dataset.ref_images = std::move(refs);
    dataset.query_images = std::move(queries);
  }
  dataset.num_refs = db.db_images.size();
  dataset.num_queries = db.q_images.size();
  // A dbStruct gives bare UTM metres: zone, lat/lon and heading stay unknown.
  const auto dbstruct_positions = [](const std::vector<PlanarPoint>& points) {
    std::vector<ImagePosition> out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      out[i].utm_east = points[i].east, out[i].utm_north = points[i].north;
    return out;
  };
  fill_geo_ground_truth(dataset, DatasetPositions{dbstruct_positions(db.utm_q), dbstruct_positions(db.utm_db)}, *radius,
                        options, "");
  dataset.ground_truth_report = {};
  dataset.ground_truth_report.file = file;
}

}  // namespace

bool has_dbstruct_mat(const fs::path& dir) { return !dbstruct_mat_files_in(dir).empty(); }

DatasetLayout dbstruct_mat_layout() {
  return {"dbstruct-mat",
          "NetVLAD's dbStruct .mat (Pittsburgh, Tokyo 24/7; MAT v5 or v7.3): positives within posDistThr metres "
          "in UTM (--positive-radius overrides)",
          "one <name>.mat holding dbStruct, images optional under database/ (or DIR) and queries/ (or "
          "queries_real/, or DIR)",
          has_dbstruct_mat,
          load_dbstruct_mat,
          kGeoGroundTruthFlags};
}

}  // namespace vprbench
