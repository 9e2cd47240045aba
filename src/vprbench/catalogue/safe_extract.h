#pragma once
// Extracting a downloaded archive (any format and filter libarchive reads: tar.gz, tar.xz, zip, ...) without
// letting it write outside its folder.
#include <cstddef>
#include <filesystem>

namespace vprbench::catalogue {

struct ExtractResult {
  std::size_t entries = 0;  // files, folders and links written
};

// Extracts `archive` into `dest`, which must not exist (it is created). Refuses, with one vprbench::Error line
// naming the archive and the entry, an entry path that is absolute or has a ".." component, a symlink whose
// target is absolute or leads out of `dest`, a hardlink to such a path, a device or fifo, and a truncated or
// damaged archive. On any failure `dest` is removed, so nothing half-extracted stays behind.
ExtractResult extract_archive_safely(const std::filesystem::path& archive, const std::filesystem::path& dest);

}  // namespace vprbench::catalogue
