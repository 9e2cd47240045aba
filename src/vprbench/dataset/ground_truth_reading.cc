#include "vprbench/dataset/ground_truth_reading.h"

#include <algorithm>
#include <limits>

#include "vprbench/core/error.h"

namespace vprbench {

std::vector<int> ListCleaner::clean(std::size_t query, const std::vector<std::int64_t>& raw,
                                    bool minus_one_is_padding) {
  const bool all_minus_one =
      !raw.empty() && std::all_of(raw.begin(), raw.end(), [](std::int64_t v) { return v == -1; });
  std::vector<int> kept;
  if (all_minus_one) return kept;  // a true negative
  kept.reserve(raw.size());
  const std::size_t dropped_before = report_.dropped_out_of_range;
  for (const std::int64_t v : raw) {
    if (v == -1 && minus_one_is_padding) continue;
    // num_refs == 0: the map size is unknown, so only negatives can be recognised as wrong.
    const bool in_range =
        v >= 0 && v <= std::numeric_limits<int>::max() && (num_refs_ == 0 || static_cast<std::uint64_t>(v) < num_refs_);
    if (!in_range) {
      ++report_.dropped_out_of_range;
      continue;
    }
    kept.push_back(static_cast<int>(v));
  }
  // Refs were listed but none survived: the file meant a match, the cleaned list says a new place.
  if (kept.empty() && report_.dropped_out_of_range > dropped_before) report_.emptied_queries.push_back(query);
  std::vector<int> sorted = kept;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  if (sorted != kept) ++report_.reordered_lists;
  return sorted;
}

void fail_file(const std::filesystem::path& file, const std::string& problem) {
  throw Error(file.string() + ": " + problem);
}

}  // namespace vprbench
