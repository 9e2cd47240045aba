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

// The ground-truth flags of a dataset (cli/dataset_flags.h, DatasetLoadOptions) that a layout may honour.
// load_dataset refuses a flag that is set but not in the chosen layout's list, naming the flag and the layout,
// so that no flag is ever silently ignored.
enum class GroundTruthFlag {
  kPositiveRadius,    // --positive-radius
  kSoftRadius,        // --soft-radius
  kSoftTolerance,     // --soft-tolerance
  kFrameTolerance,    // --frame-tolerance
  kHeadingThreshold,  // --heading-threshold
  kMslsSubset,        // --msls-subset
};

// "--positive-radius", ...
const char* ground_truth_flag_name(GroundTruthFlag flag);

// The flags `options` sets, in the order of the enum.
std::vector<GroundTruthFlag> ground_truth_flags_set(const DatasetLoadOptions& options);

struct DatasetLayout {
  std::string name;         // e.g. "vprbench-template"
  std::string description;  // one line for `vprbench formats`
  std::string looks_for;    // what the folder holds, for `vprbench formats` and the no-layout error
  // Does `dir` (an existing folder) look like this layout? Cheap: names only, no file is read.
  std::function<bool(const std::filesystem::path& dir)> detect;
  // Fills `dataset` (name and root already set) from `dir`, as given on the command line so that errors
  // name the paths the user typed. Throws vprbench::Error naming the file and the problem.
  // The layout builds its ground truth with every flag of this list that is set, and records how in
  // dataset.ground_truth_notes.
  std::function<void(const std::filesystem::path& dir, const DatasetLoadOptions& options, Dataset& dataset)> load;
  std::vector<GroundTruthFlag> flags;  // what it honours; any other flag set is refused before `load` runs
};

// All layouts, in the order they are tried.
const std::vector<DatasetLayout>& dataset_layouts();

// The layout whose detector accepts `dir`; throws vprbench::Error "<dir>: no known dataset layout fits ..."
// naming every layout and what it looks for when none does, and "<dir>: ambiguous dataset folder: it fits the
// layouts A and B; choose one with --format A" when more than one does (detectors are meant to be disjoint).
const DatasetLayout& detect_dataset_layout(const std::filesystem::path& dir);

// The layout of that name (--format); throws vprbench::Error naming every layout when there is none.
const DatasetLayout& dataset_layout_named(const std::string& name);

// Throws vprbench::Error "<dir>: --soft-radius does not apply to the frame-aligned layout (it takes
// --frame-tolerance, --soft-tolerance)" for the first flag set in `options` that `layout` does not honour.
void check_ground_truth_flags(const DatasetLayout& layout, const DatasetLoadOptions& options,
                              const std::filesystem::path& dir);

// For loaders: reads the ground-truth file of dataset.root for dataset.num_refs into `dataset` (ground
// truth, report, num_queries) and returns the file it read.
std::filesystem::path load_dataset_ground_truth(Dataset& dataset);

}  // namespace vprbench
