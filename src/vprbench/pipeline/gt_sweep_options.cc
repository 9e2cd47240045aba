#include "vprbench/pipeline/gt_sweep_options.h"

#include "vprbench/core/error.h"

namespace vprbench {

namespace fs = std::filesystem;

void GtSweepCommandOptions::check() const {
  if (techniques.empty()) throw Error("gt-sweep: give at least one --technique (e.g. precomputed:DIR, hog)");
  if (dataset.empty()) throw Error("gt-sweep: give the dataset with --dataset");
  RunOptions::check("gt-sweep");
  if (tolerances.empty()) throw Error("gt-sweep: --tolerance: give at least one tolerance");
  std::error_code ec;
  if (!fs::exists(dataset, ec)) throw Error(dataset.string() + ": no such dataset folder (--dataset)");
  if (!fs::is_directory(dataset, ec)) throw Error(dataset.string() + ": --dataset is a file, not a dataset folder");
}

}  // namespace vprbench
