#include "vprbench/pipeline/gt_sweep_options.h"

#include "vprbench/analysis/gt_sweep.h"
#include "vprbench/core/error.h"
#include "vprbench/core/protocol.h"

namespace vprbench {

namespace fs = std::filesystem;

void GtSweepCommandOptions::check() const {
  const auto prefixed = [](const Error& e) { return Error(std::string("gt-sweep: ") + e.what()); };
  if (techniques.empty()) throw Error("gt-sweep: give at least one --technique (e.g. precomputed:DIR, hog)");
  if (dataset.empty()) throw Error("gt-sweep: give the dataset with --dataset");
  if (out.empty()) throw Error("gt-sweep: give an output folder with --out");
  try {
    (void)parse_protocol(protocol);
    (void)analysis::parse_gt_centre(centre);
    (void)analysis::parse_tolerances(tolerance);
  } catch (const Error& e) {
    throw prefixed(e);
  }
  if (threads < 0)
    throw Error("gt-sweep: --threads must be 0 (all cores) or a positive number, got " + std::to_string(threads));
  if (images.max_pixels == 0) throw Error("gt-sweep: --max-image-pixels must be a positive number of pixels, got 0");
  std::error_code ec;
  if (!fs::exists(dataset, ec)) throw Error(dataset.string() + ": no such dataset folder (--dataset)");
  if (!fs::is_directory(dataset, ec)) throw Error(dataset.string() + ": --dataset is a file, not a dataset folder");
}

}  // namespace vprbench
