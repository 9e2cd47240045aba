#pragma once
// Reading a variation-quantified set from a folder: its layout (pointfeatures, qut-multilane, mit-multiillum,
// layout.json) detected from the files, or forced by name. (Declaration only on this branch: the definition
// comes with the layouts' branch of issue 10.)
#include <filesystem>
#include <string>

#include "vprbench/dataset/variations/variation_set.h"

namespace vprbench {

VariationSet load_variation_set(const std::filesystem::path& dir, const std::string& layout = "");

}  // namespace vprbench
