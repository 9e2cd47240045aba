// A folder with a ground-truth file and no images: valid when every technique is precomputed. The number
// of queries comes from the ground truth; the number of refs from the caller's hint (the first
// technique's scores), 0 until then, which defers the ground truth's out-of-range checks.
#include "vprbench/dataset/formats/entries.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

bool is_ground_truth_alone(const fs::path& dir) {
  // query/ or ref/, of any kind, make the folder the template's (vprbench-template names what is wrong).
  if (entry_exists(dir / "query") || entry_exists(dir / "ref")) return false;
  return !ground_truth_file_in(dir).empty();
}

void load_ground_truth_alone(const fs::path&, const DatasetLoadOptions& options, Dataset& dataset) {
  dataset.num_refs = options.num_refs_hint;
  load_dataset_ground_truth(dataset);
  fill_soft_tolerance(dataset, options);
}

}  // namespace

DatasetLayout ground_truth_only_layout() {
  return {"ground-truth-only",
          "ground truth alone, for precomputed techniques: the number of refs comes from their scores",
          "a ground-truth file (" + ground_truth_file_names_phrase() + ") and no query/ or ref/ folder",
          is_ground_truth_alone,
          load_ground_truth_alone,
          {GroundTruthFlag::kSoftTolerance}};
}

}  // namespace vprbench
