#pragma once
// The open table of variation-set layouts (the folder structures `vprbench invariance` reads): one entry
// per layout in its own file under dataset/variations/layouts/, declared in layouts/entries.h and listed in
// variation_layouts.cc, the same shape as the dataset layouts (dataset/dataset_layouts.h). docs/invariance.md
// describes each layout and the layout.json schema.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "vprbench/dataset/variations/variation_set.h"

namespace vprbench {

struct VariationLayout {
  std::string name;         // e.g. "pointfeatures"
  std::string description;  // one line for `vprbench formats`
  std::string looks_for;    // what the folder holds, for `vprbench formats` and the no-layout error
  // Does `dir` (an existing folder) look like this layout? Cheap: names only, no file is read.
  std::function<bool(const std::filesystem::path& dir)> detect;
  // Fills set.keyframe and set.axes (root, name and layout already set) from `dir`, as given, so that errors
  // name the paths the user typed. Throws vprbench::Error naming the file and the problem. Image files need
  // not exist (they score 0 later); load_variation_set checks the keyframe.
  std::function<void(const std::filesystem::path& dir, VariationSet& set)> load;
};

// All layouts, in the order `vprbench formats` lists them.
const std::vector<VariationLayout>& variation_layouts();

// Reads the variation set in `dir` through `layout` (a name of the table), or through the one layout whose
// detector accepts the folder when `layout` is empty. Throws vprbench::Error (one line) when `dir` is not a
// folder, when two layouts fit it (naming both), when none does (naming every layout and what it looks
// for), when `layout` is not a known name (listing the names), when the layout's files are wrong, or when
// the keyframe is not a file. Missing step images are not an error.
VariationSet load_variation_set(const std::filesystem::path& dir, const std::string& layout = "");

}  // namespace vprbench
