#include "vprbench/dataset/dataset_layouts.h"

#include "vprbench/core/error.h"
#include "vprbench/dataset/formats/entries.h"

namespace vprbench {

const std::vector<DatasetLayout>& dataset_layouts() {
  static const std::vector<DatasetLayout> entries = {
      msls_layout(),  // before the template: an MSLS city has a query/ folder too
      vprbench_template_layout(),
      dbstruct_mat_layout(),
      ground_truth_only_layout(),
  };
  return entries;
}

const DatasetLayout& detect_dataset_layout(const std::filesystem::path& dir) {
  for (const auto& layout : dataset_layouts())
    if (layout.detect(dir)) return layout;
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
