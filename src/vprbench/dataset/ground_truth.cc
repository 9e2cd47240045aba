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

fs::path find_ground_truth_file(const fs::path& dataset_dir) {
  fs::path found = ground_truth_file_in(dataset_dir);
  if (!found.empty()) return found;
  throw Error(dataset_dir.string() + ": no ground-truth file (" + ground_truth_file_names_phrase() + ")");
}

}  // namespace vprbench
