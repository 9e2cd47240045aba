#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "vprbench/dataset/dataset.h"

// The open table of dataset folder layouts. Each layout is one entry in its own file under
// dataset/formats/, declared in formats/entries.h and listed in dataset_layouts.cc; load_dataset takes
// the one whose detector accepts the folder (docs/datasets.md, "Adding a dataset format").
namespace vprbench {

struct DatasetLayout {
  std::string name;         // e.g. "vprbench-template"
  std::string description;  // one line for `vprbench formats`
  std::string looks_for;    // what the folder holds, for `vprbench formats` and the no-layout error
  // Does `dir` (an existing folder) look like this layout? Cheap: names only, no file is read.
  std::function<bool(const std::filesystem::path& dir)> detect;
  // Fills `dataset` (name and root already set) from `dir`, as given on the command line so that errors
  // name the paths the user typed. Throws vprbench::Error naming the file and the problem.
  std::function<void(const std::filesystem::path& dir, const DatasetLoadOptions& options, Dataset& dataset)> load;
};

// All layouts, in the order they are tried.
const std::vector<DatasetLayout>& dataset_layouts();

// The layout whose detector accepts `dir`; throws vprbench::Error "<dir>: no known dataset layout fits ..."
// naming every layout and what it looks for when none does, and "<dir>: ambiguous dataset folder: it fits the
// layouts A and B; choose one with --format A" when more than one does (detectors are meant to be disjoint).
const DatasetLayout& detect_dataset_layout(const std::filesystem::path& dir);

// The layout of that name (--format); throws vprbench::Error naming every layout when there is none.
const DatasetLayout& dataset_layout_named(const std::string& name);

// For loaders: reads the ground-truth file of dataset.root for dataset.num_refs into `dataset` (ground
// truth, report, num_queries) and returns the file it read.
std::filesystem::path load_dataset_ground_truth(Dataset& dataset);

}  // namespace vprbench
