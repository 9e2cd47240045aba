#pragma once
// The image-reading flags every command that decodes images shares: --allow-damaged-images and
// --max-image-pixels (io/image_io.h, ImageReadOptions).
#include <CLI/CLI.hpp>

#include "vprbench/io/image_io.h"

namespace vprbench::cli {

// Binds the flags to `images`, which must outlive the parse (a field of the command's shared arguments).
void add_image_read_flags(CLI::App* sub, ImageReadOptions& images);

}  // namespace vprbench::cli
