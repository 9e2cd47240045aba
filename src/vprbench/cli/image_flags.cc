#include "vprbench/cli/image_flags.h"

namespace vprbench::cli {

void add_image_read_flags(CLI::App* sub, ImageReadOptions& images) {
  sub->add_flag("--allow-damaged-images", images.allow_damaged,
                "decode truncated images anyway (counted in a warning and the run's notes) instead of refusing them");
  sub->add_option("--max-image-pixels", images.max_pixels,
                  "refuse images of more pixels than this (width x height, read before decoding)")
      ->capture_default_str();
}

}  // namespace vprbench::cli
