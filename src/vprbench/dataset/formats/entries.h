#pragma once
#include "vprbench/dataset/dataset_layouts.h"
#include "vprbench/dataset/ground_truth_formats.h"

// One line per dataset format: each is defined in its own file in this folder. Add yours here and in the
// table it belongs to (ground_truth_formats.cc or dataset_layouts.cc).
namespace vprbench {
GroundTruthFormat vprbench_npy_ground_truth();
GroundTruthFormat plain_npy_ground_truth();
GroundTruthFormat csv_ground_truth();

DatasetLayout vprbench_template_layout();
DatasetLayout ground_truth_only_layout();
DatasetLayout gmberton_layout();
// The gmberton loader on any two folders (DIR/database and DIR/queries, or --database/--queries).
void load_gmberton_folders(const std::filesystem::path& database_dir, const std::filesystem::path& queries_dir,
                           const DatasetLoadOptions& options, Dataset& dataset);
DatasetLayout frame_aligned_layout();
DatasetLayout gps_csv_layout();

// Shared by the geo-tagged layouts (gmberton, GPS CSV, dbStruct .mat, MSLS).
inline constexpr double kGeoDefaultPositiveRadiusM = 25.0;  // VPR-methods-evaluation's default
// Throws vprbench::Error naming --soft-radius unless it is wider than the positives' radius.
void check_soft_radius(double soft_radius_m, double positive_radius_m);
// For every geo-tagged layout (geo_ground_truth.cc): the ground truth of `positions` (refs within
// `positive_radius_m` in UTM, and within --heading-threshold when given), its soft band (--soft-radius; refs
// beyond the positives but within that radius), the positions kept on `dataset`, and the note saying how it was
// built (dataset.ground_truth_notes). `source` says where the positions come from ("from the image names"); empty
// for the layouts whose positives a file defines by its own radius (dbStruct, MSLS), which note only a soft band.
void fill_geo_ground_truth(Dataset& dataset, DatasetPositions positions, double positive_radius_m,
                           const DatasetLoadOptions& options, const std::string& source);
// Every layout whose queries and refs are indexed frames (the VPR-Bench template, ground truth alone,
// frame-aligned traversals): --soft-tolerance K makes the refs r with |r - q| <= K that are not positives of
// query q soft, and notes it. Nothing without the flag, or while the map size is unknown (0).
void fill_soft_tolerance(Dataset& dataset, const DatasetLoadOptions& options);
// The flags every geo-tagged layout honours.
inline const std::vector<GroundTruthFlag> kGeoGroundTruthFlags = {GroundTruthFlag::kPositiveRadius,
                                                                  GroundTruthFlag::kSoftRadius};
// DIR/database.csv and DIR/queries.csv: a GPS CSV set, whose database/ and queries/ folders are not then read
// as gmberton's or as frame-aligned traversals.
bool has_gps_csv_files(const std::filesystem::path& dir);
DatasetLayout dbstruct_mat_layout();
// A .mat file in DIR: a dbStruct set, whose database/ and queries/ folders are not then read as gmberton's or as
// frame-aligned traversals.
bool has_dbstruct_mat(const std::filesystem::path& dir);
DatasetLayout msls_layout();
}  // namespace vprbench
