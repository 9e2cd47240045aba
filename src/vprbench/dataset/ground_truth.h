#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace vprbench {

// Per query, the set of reference indices that show the same place. An empty set is a true negative
// (a new place with no match in the map). Rows are matched to queries by position, as in VPR-Bench.
struct GroundTruth {
  std::vector<std::vector<int>> refs;  // refs[q] sorted, unique, each in 0..num_refs-1
  // Soft ground truth (VPR_Tutorial; empty = none, else one row per query): refs within a wider bound than the
  // positives (--soft-radius, --soft-tolerance) and not in refs[q]. They count neither as correct nor as
  // wrong: evaluation moves them below every other ref of the row before ranking (docs/metrics.md).
  std::vector<std::vector<int>> soft_refs{};

  std::size_t num_queries() const { return refs.size(); }
  bool is_true_negative(std::size_t q) const { return refs[q].empty(); }
  bool contains(std::size_t q, int ref) const;
  std::size_t num_true_negatives() const;
};

// What the loader did to the file's contents, so the caller can say it once.
struct GroundTruthLoadReport {
  std::filesystem::path file;
  std::size_t dropped_out_of_range = 0;  // ref indices outside 0..R-1, removed
  std::size_t reordered_lists = 0;       // lists that were unsorted or had duplicates
  // Queries whose every listed ref was out of range: dropping them turned the query into a true negative
  // (a new place), which changes the metrics, so the caller names them rather than let it pass silently.
  std::vector<std::size_t> emptied_queries;
};

// The one warning line (without "vprbench: warning: ") for what cleaning did, or "" when no ref was dropped:
// "FILE: dropped N ground-truth ref indices outside 0..R-1; K queries lost every ref and now count as true
// negatives (new places): 3, 7, ... (K in all)". `num_refs` 0 means the map size is not known yet.
std::string ground_truth_cleaning_warning(const GroundTruthLoadReport& report, std::size_t num_refs);

// Reads a ground-truth file in any format of the table (dataset/ground_truth_formats.h: VPR-Bench's object
// array .npy, a plain integer .npy, ground_truth.csv), the format picked from the file itself.
// Lists `[-1]` or empty mean a true negative. Indices outside 0..num_refs-1 are dropped and counted in
// the report. Throws vprbench::Error naming the file on anything malformed or of no known format.
GroundTruth load_ground_truth_file(const std::filesystem::path& file, std::size_t num_refs,
                                   GroundTruthLoadReport* report = nullptr);

// Finds the ground-truth file of a dataset folder: the first of the names the formats look for, in table
// order (ground_truth_new.npy, then ground_truth.csv). Throws vprbench::Error when none exists.
std::filesystem::path find_ground_truth_file(const std::filesystem::path& dataset_dir);

}  // namespace vprbench
