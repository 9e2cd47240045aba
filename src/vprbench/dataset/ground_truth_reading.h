#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/dataset/ground_truth.h"

// What every ground-truth reader (dataset/formats/*_ground_truth.cc) shares, so that each format only
// says how its file lists the refs of a query and all formats clean and report the lists the same way.
namespace vprbench {

// Turns one query's raw indices into the sorted, unique, in-range list, counting what changed in the report.
class ListCleaner {
 public:
  ListCleaner(std::size_t num_refs, GroundTruthLoadReport& report) : num_refs_(num_refs), report_(report) {}

  // A list of only -1 is VPR-Bench's "no match" marker ([-1]): a true negative. With `minus_one_is_padding`
  // (the fill of a (Q, K) array) other -1 entries are skipped without being counted as out of range.
  // `query` is the row's query index: a list that loses every ref is recorded under it (emptied_queries).
  std::vector<int> clean(std::size_t query, const std::vector<std::int64_t>& raw, bool minus_one_is_padding);

 private:
  std::size_t num_refs_;  // 0 = unknown: only negative indices can be recognised as wrong
  GroundTruthLoadReport& report_;
};

// Throws vprbench::Error "<file>: <problem>".
[[noreturn]] void fail_file(const std::filesystem::path& file, const std::string& problem);

}  // namespace vprbench
