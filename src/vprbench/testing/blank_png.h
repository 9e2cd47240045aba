#pragma once
#include <cstdint>
#include <filesystem>

namespace vprbench::testing {

// Writes a valid all-black 1-bit greyscale PNG of any size without holding its pixels: the zlib stream
// is written by hand (deflate's fixed codes, one literal then <length 258, distance 1> copies), so a
// 25000 x 25000 image is about 500 KB on disk and in memory while it decodes to 1.9 GB of BGR.
void write_blank_png(const std::filesystem::path& file, std::uint32_t width, std::uint32_t height);

}  // namespace vprbench::testing
