#include "vprbench/dataset/dataset_layouts.h"

#include <algorithm>

#include "vprbench/core/error.h"
#include "vprbench/dataset/formats/entries.h"

namespace vprbench {

const std::vector<DatasetLayout>& dataset_layouts() {
  static const std::vector<DatasetLayout> entries = {
      // Each folder fits one layout (detect_dataset_layout refuses two), so the order is only the one
      // `vprbench formats` lists them in.
      msls_layout(),     vprbench_template_layout(), dbstruct_mat_layout(), ground_truth_only_layout(),
      gmberton_layout(), frame_aligned_layout(),     gps_csv_layout(),
  };
  return entries;
}

const DatasetLayout& detect_dataset_layout(const std::filesystem::path& dir) {
  // Every detector is asked, so that a folder two layouts accept is an error rather than the first one's.
  std::vector<const DatasetLayout*> accepting;
  for (const auto& layout : dataset_layouts())
    if (layout.detect(dir)) accepting.push_back(&layout);
  if (accepting.size() == 1) return *accepting.front();
  if (accepting.size() > 1) {
    std::string names;
    for (const auto* layout : accepting) names.append(names.empty() ? "" : " and ").append(layout->name);
    throw Error(dir.string() + ": ambiguous dataset folder: it fits the layouts " + names +
                "; choose one with --format " + accepting.front()->name);
  }
  std::string known;
  for (const auto& layout : dataset_layouts())
    known += (known.empty() ? "" : "; ") + layout.name + ": " + layout.looks_for;
  throw Error(dir.string() + ": no known dataset layout fits this folder (" + known + ")");
}

const DatasetLayout& dataset_layout_named(const std::string& name) {
  std::string known;
  for (const auto& layout : dataset_layouts()) {
    if (layout.name == name) return layout;
    known += (known.empty() ? "" : ", ") + layout.name;
  }
  throw Error("--format: no dataset layout named \"" + name + "\" (known: " + known + ")");
}

const char* ground_truth_flag_name(GroundTruthFlag flag) {
  switch (flag) {
    case GroundTruthFlag::kPositiveRadius:
      return "--positive-radius";
    case GroundTruthFlag::kSoftRadius:
      return "--soft-radius";
    case GroundTruthFlag::kSoftTolerance:
      return "--soft-tolerance";
    case GroundTruthFlag::kFrameTolerance:
      return "--frame-tolerance";
    case GroundTruthFlag::kHeadingThreshold:
      return "--heading-threshold";
    case GroundTruthFlag::kMslsSubset:
      return "--msls-subset";
  }
  return "?";
}

std::vector<GroundTruthFlag> ground_truth_flags_set(const DatasetLoadOptions& options) {
  std::vector<GroundTruthFlag> set;
  if (options.positive_radius_m) set.push_back(GroundTruthFlag::kPositiveRadius);
  if (options.soft_radius_m) set.push_back(GroundTruthFlag::kSoftRadius);
  if (options.soft_tolerance_frames) set.push_back(GroundTruthFlag::kSoftTolerance);
  if (options.frame_tolerance) set.push_back(GroundTruthFlag::kFrameTolerance);
  if (options.heading_threshold_deg) set.push_back(GroundTruthFlag::kHeadingThreshold);
  if (!options.msls_subset.empty()) set.push_back(GroundTruthFlag::kMslsSubset);
  return set;
}

void check_ground_truth_flags(const DatasetLayout& layout, const DatasetLoadOptions& options,
                              const std::filesystem::path& dir) {
  for (const GroundTruthFlag flag : ground_truth_flags_set(options)) {
    if (std::find(layout.flags.begin(), layout.flags.end(), flag) != layout.flags.end()) continue;
    std::string takes;
    for (const GroundTruthFlag honoured : layout.flags)
      takes.append(takes.empty() ? "" : ", ").append(ground_truth_flag_name(honoured));
    throw Error(dir.string() + ": " + ground_truth_flag_name(flag) + " does not apply to the " + layout.name +
                " layout (" + (takes.empty() ? "it takes no ground-truth flag" : "it takes " + takes) + ")");
  }
}

std::filesystem::path load_dataset_ground_truth(Dataset& dataset) {
  const auto file = find_ground_truth_file(dataset.root);
  dataset.ground_truth = load_ground_truth_file(file, dataset.num_refs, &dataset.ground_truth_report);
  dataset.num_queries = dataset.ground_truth.num_queries();
  return file;
}

}  // namespace vprbench
