#include "vprbench/pipeline/run_options.h"

#include "vprbench/core/error.h"

namespace vprbench {

OutputMode output_mode_of(bool resume, bool append) {
  if (resume && append) throw Error("--resume and --append: give one of them");
  return resume ? OutputMode::kResume : append ? OutputMode::kAppend : OutputMode::kNew;
}

void RunOptions::check(const std::string& command) const {
  if (out.empty()) throw Error(command + ": give an output folder with --out");
  if (threads < 0)
    throw Error(command + ": --threads must be 0 (all cores) or a positive count, got " + std::to_string(threads));
  if (images.max_pixels == 0) throw Error(command + ": --max-image-pixels must be a positive number of pixels, got 0");
  if (force && mode != OutputMode::kNew) throw Error(command + ": --force replaces a record; it cannot be resumed");
}

}  // namespace vprbench
