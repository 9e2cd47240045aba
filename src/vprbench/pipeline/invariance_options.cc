#include "vprbench/pipeline/invariance_options.h"

#include "vprbench/core/error.h"

namespace vprbench {

namespace fs = std::filesystem;

void InvarianceCommandOptions::check() const {
  if (techniques.empty()) throw Error("invariance: give at least one --technique (an image technique, e.g. hog)");
  if (datasets.empty()) throw Error("invariance: give at least one --dataset (a variation-set folder)");
  RunOptions::check("invariance");
  for (const auto& dir : datasets) {
    std::error_code ec;
    if (!fs::exists(dir, ec)) throw Error(dir.string() + ": no such variation-set folder (--dataset)");
    if (!fs::is_directory(dir, ec)) throw Error(dir.string() + ": --dataset is a file, not a variation-set folder");
  }
}

}  // namespace vprbench
