#pragma once
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/dataset/image_position.h"

namespace vprbench {

// How a dataset folder is read (the eval flags of cli/dataset_flags.h). Each layout uses what applies to it.
struct DatasetLoadOptions {
  // When the folder has no ref images, the number of refs must come from elsewhere (the matching data of
  // a precomputed technique). 0 = unknown: out-of-range checks of the ground truth are then deferred.
  std::size_t num_refs_hint = 0;
  std::string format;  // --format NAME: read with this layout instead of detecting it ("" = detect)
  // Geo-tagged layouts (gmberton, dbStruct .mat, MSLS, GPS CSV): a reference is a positive of a query within
  // this distance in metres (--positive-radius; a dbStruct's own posDistThr when not given).
  std::optional<double> positive_radius_m;
  // Soft ground truth (VPR_Tutorial; --soft-radius metres or --soft-tolerance frames): references beyond the
  // positives but within this wider bound count neither as correct nor as wrong.
  std::optional<double> soft_radius_m;
  std::optional<std::size_t> soft_tolerance_frames;
  // Frame-aligned traversals: query i's positives are refs i-k..i+k (--frame-tolerance k).
  std::optional<std::size_t> frame_tolerance;
  std::optional<double> heading_threshold_deg;  // GPS CSV with headings: positives also within this angle
  std::string msls_subset;                      // MSLS: --msls-subset (e.g. night, day, sideways)
  // --database DIR --queries DIR: two loose folders in gmberton's naming, read as one gmberton dataset in place of
  // the folder given to load_dataset (both set or neither).
  std::filesystem::path database_dir, queries_dir;
};

// A dataset as loaded from a folder in one of the layouts of dataset/dataset_layouts.h: the VPR-Bench
// template (DIR/query/<int>.<ext>, DIR/ref/<int>.<ext>, and a ground-truth file; images ordered by the
// integer in their name), or ground truth alone (every technique must then be precomputed; its sizes come
// from the ground truth and, for the reference count, from the first technique's data; see `has_images`).
struct Dataset {
  std::string name;  // the folder's name
  std::filesystem::path root;
  std::vector<std::filesystem::path> query_images;  // ordered by integer name
  std::vector<std::filesystem::path> ref_images;
  GroundTruth ground_truth;
  GroundTruthLoadReport ground_truth_report;
  std::size_t num_queries = 0;
  std::size_t num_refs = 0;  // 0 when there are no ref images and no other source of the size yet

  // Geo-tagged layouts (gmberton, gps-csv, dbstruct-mat, msls) keep each image's position here, besides the
  // ground truth they build from it: UTM east/north always, zone/letter, lat/lon and heading where the layout
  // has them (dataset/image_position.h). nullopt for the layouts without coordinates (template, frame-aligned).
  std::optional<DatasetPositions> positions;

  // How the layout built the ground truth, where it did not just read a file ("ground truth built by the
  // gmberton layout: refs within 25 m ..."): recorded in results.json's notes of every run on the dataset.
  std::vector<std::string> ground_truth_notes;

  std::string layout;               // the layout that read it (dataset/dataset_layouts.h)
  DatasetLoadOptions load_options;  // as given, so that a reload reads it the same way

  bool has_images() const { return !query_images.empty() && !ref_images.empty(); }
};

// Loads a dataset folder through the first layout that fits it (or options.database_dir and queries_dir, when
// set, through the gmberton layout: `dir` is then only the dataset's root, as loose_dataset_root gives it). Throws
// vprbench::Error (one line naming the file and the problem) when the folder, a ground-truth file or an image name is
// wrong, or when no layout fits.
Dataset load_dataset(const std::filesystem::path& dir, const DatasetLoadOptions& options = {});

// A dataset of ground truth alone learns its map size from the first technique's scores: reloads `dataset`
// with that size as its hint, so that out-of-range ground-truth refs are dropped (and counted) against it.
// Returns the cleaning warning to show (ground_truth_cleaning_warning), or "" when there is none. Nothing when
// dataset.num_refs is already known.
std::string settle_map_size(Dataset& dataset, std::size_t num_refs);

// The folder that stands for loose --database/--queries folders: their parent when they share one, else the
// deepest folder holding both. load_dataset names the dataset after it when the parent is shared, else
// "<database folder>+<queries folder>".
std::filesystem::path loose_dataset_root(const std::filesystem::path& database_dir,
                                         const std::filesystem::path& queries_dir);

// Lists the images of one folder ordered by their integer names; throws on a non-integer name or two
// files with the same integer. Accepts jpg/jpeg/png/bmp in any case; other files are ignored. An entry
// named like an image that is not a readable file (a directory, a dangling link, a link loop) is an error
// naming it, and so is `folder` when it is not a folder.
std::vector<std::filesystem::path> list_images_by_index(const std::filesystem::path& folder);

// True when something of any kind (file, folder, dangling or looping link) has this name: what a layout's
// detector asks before its loader says what is wrong with it.
bool entry_exists(const std::filesystem::path& path);

}  // namespace vprbench
