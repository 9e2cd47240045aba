#pragma once
#include <filesystem>
#include <string_view>

namespace vprbench {

// Writes `contents` to `file` through a temporary name in the same folder, then renames it into place,
// so a reader never sees a half-written file and a rerun replaces the old one. Creates parent folders.
// Throws vprbench::Error naming the file on failure.
void write_file_atomically(const std::filesystem::path& file, std::string_view contents);

}  // namespace vprbench
