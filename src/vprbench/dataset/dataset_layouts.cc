#include "vprbench/dataset/dataset_layouts.h"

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

std::filesystem::path load_dataset_ground_truth(Dataset& dataset) {
  const auto file = find_ground_truth_file(dataset.root);
  dataset.ground_truth = load_ground_truth_file(file, dataset.num_refs, &dataset.ground_truth_report);
  dataset.num_queries = dataset.ground_truth.num_queries();
  return file;
}

}  // namespace vprbench
