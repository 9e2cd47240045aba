#pragma once
// One line per variation-set layout: each is defined in its own file in this folder. Add yours here and in
// the table of ../variation_layouts.cc. The helpers below are shared by the naming layouts.
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/dataset/variations/variation_layouts.h"

namespace vprbench {

VariationLayout pointfeatures_layout();
VariationLayout qut_multilane_layout();
VariationLayout mit_multiillum_layout();
VariationLayout layout_json_layout();

// The names of the folders directly in `dir` (links to folders included), in name order. Unreadable
// entries are skipped: a detector must not throw, and a loader names what it then misses.
std::vector<std::string> subfolder_names(const std::filesystem::path& dir);

// `value` in decimal, zero-padded to `width` digits: padded(7, 3) = "007".
std::string padded(int value, int width);

// Throws vprbench::Error "<dir>/<name>: <why>" unless dir/name is a folder.
void require_folder(const std::filesystem::path& dir, const std::string& name, const std::string& why);

}  // namespace vprbench
