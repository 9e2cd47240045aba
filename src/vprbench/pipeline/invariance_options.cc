#include "vprbench/pipeline/invariance_options.h"

#include "vprbench/core/error.h"
#include "vprbench/core/protocol.h"

namespace vprbench {

namespace fs = std::filesystem;

void InvarianceCommandOptions::check() const {
  if (techniques.empty()) throw Error("invariance: give at least one --technique (an image technique, e.g. hog)");
  if (datasets.empty()) throw Error("invariance: give at least one --dataset (a variation-set folder)");
  if (out.empty()) throw Error("invariance: give an output folder with --out");
  try {
    (void)parse_protocol(protocol);
  } catch (const Error& e) {
    throw Error(std::string("invariance: ") + e.what());
  }
  if (threads < 0)
    throw Error("invariance: --threads must be 0 (all cores) or a positive number, got " + std::to_string(threads));
  if (images.max_pixels == 0) throw Error("invariance: --max-image-pixels must be a positive number of pixels, got 0");
  for (const auto& dir : datasets) {
    std::error_code ec;
    if (!fs::exists(dir, ec)) throw Error(dir.string() + ": no such variation-set folder (--dataset)");
    if (!fs::is_directory(dir, ec)) throw Error(dir.string() + ": --dataset is a file, not a variation-set folder");
  }
}

}  // namespace vprbench
