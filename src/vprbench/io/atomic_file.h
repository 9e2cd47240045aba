#pragma once
#include <cstddef>
#include <filesystem>
#include <string_view>

namespace vprbench {

// Writes `contents` to `file` through a temporary name in the same folder, then renames it into place,
// so a reader never sees a half-written file and a rerun replaces the old one. Creates parent folders.
// Throws vprbench::Error naming the file on failure.
void write_file_atomically(const std::filesystem::path& file, std::string_view contents);

// True for the temporary names write_file_atomically uses ("<file>.tmp.<pid>.<random>").
bool is_temporary_file(const std::filesystem::path& file);
// Removes the temporary files an interrupted writer left anywhere under `folder`; returns how many.
std::size_t remove_temporary_files(const std::filesystem::path& folder);

}  // namespace vprbench
