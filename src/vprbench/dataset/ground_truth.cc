#include "vprbench/dataset/ground_truth.h"

#include <algorithm>

#include "vprbench/core/error.h"
#include "vprbench/dataset/ground_truth_formats.h"

namespace vprbench {

namespace fs = std::filesystem;

bool GroundTruth::contains(std::size_t q, int ref) const {
  if (q >= refs.size()) return false;
  return std::binary_search(refs[q].begin(), refs[q].end(), ref);
}

std::size_t GroundTruth::num_true_negatives() const {
  return static_cast<std::size_t>(std::count_if(refs.begin(), refs.end(), [](const auto& r) { return r.empty(); }));
}

GroundTruth load_ground_truth_file(const fs::path& file, std::size_t num_refs, GroundTruthLoadReport* report) {
  GroundTruthLoadReport local;
  GroundTruthLoadReport& r = report ? *report : local;
  r = GroundTruthLoadReport{};
  r.file = file;
  std::error_code ec;
  if (!fs::exists(file, ec)) fail_file(file, "ground-truth file does not exist");
  ListCleaner cleaner(num_refs, r);
  const GroundTruthFile probe(file);
  const GroundTruth gt = detect_ground_truth_format(probe).read(probe, cleaner);
  if (gt.refs.empty()) fail_file(file, "ground truth lists no queries");
  return gt;
}

std::string ground_truth_cleaning_warning(const GroundTruthLoadReport& report, std::size_t num_refs) {
  if (report.dropped_out_of_range == 0) return "";
  std::string text = report.file.string() + ": dropped " + std::to_string(report.dropped_out_of_range) +
                     " ground-truth ref indices " +
                     (num_refs ? "outside 0.." + std::to_string(num_refs - 1) : std::string("below 0"));
  const auto& emptied = report.emptied_queries;
  if (emptied.empty()) return text;
  // The first few by index, then the count: enough to find them in the file without flooding the console.
  constexpr std::size_t kNamed = 5;
  const bool one = emptied.size() == 1;
  text += "; " + std::to_string(emptied.size()) + (one ? " query" : " queries") + " lost every ref and now " +
          (one ? "counts as a true negative (new place): " : "count as true negatives (new places): ");
  for (std::size_t i = 0; i < std::min(emptied.size(), kNamed); ++i)
    text += (i ? ", " : "") + std::to_string(emptied[i]);
  if (emptied.size() > kNamed) text += ", ... (" + std::to_string(emptied.size()) + " in all)";
  return text;
}

fs::path find_ground_truth_file(const fs::path& dataset_dir) {
  fs::path found = ground_truth_file_in(dataset_dir);
  if (!found.empty()) return found;
  throw Error(dataset_dir.string() + ": no ground-truth file (" + ground_truth_file_names_phrase() + ")");
}

}  // namespace vprbench
