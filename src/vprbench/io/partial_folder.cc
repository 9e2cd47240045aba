#include "vprbench/io/partial_folder.h"

#include <unistd.h>

#include <cstdint>

#include "vprbench/core/error.h"

namespace vprbench {

namespace fs = std::filesystem;

namespace {

// ".<name>.partial-<pid>" beside `out` (built with append: GCC 12 warns falsely on "literal" + std::string).
fs::path partial_folder_name(const fs::path& out) {
  std::string name = ".";
  name.append(out.filename().string()).append(".partial-").append(std::to_string(::getpid()));
  return out.parent_path() / name;
}

}  // namespace

fs::path folder_without_trailing_slash(fs::path p) {
  p = p.lexically_normal();
  if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();
  return p;
}

void check_replaceable_out(const fs::path& out, bool force, const std::string& marker, const std::string& not_empty,
                           const std::string& no_marker) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(out, ec))) return;
  if (!fs::is_directory(out, ec)) throw Error(out.string() + ": --out exists and is not a folder");
  if (fs::is_empty(out, ec)) return;
  if (!force) throw Error(out.string() + ": " + not_empty);
  if (!fs::is_regular_file(out / marker, ec)) throw Error(out.string() + ": " + no_marker);
}

PartialFolder::PartialFolder(const fs::path& out, std::string what)
    : path_(partial_folder_name(out)), what_(std::move(what)) {
  std::error_code ec;
  fs::remove_all(path_, ec);
  fs::create_directories(path_, ec);
  if (ec) throw Error(path_.string() + ": cannot create folder (" + ec.message() + ")");
}

PartialFolder::~PartialFolder() {
  std::error_code ec;
  if (!moved_) fs::remove_all(path_, ec);
}

void PartialFolder::move_to(const fs::path& out) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(out, ec)) && fs::remove_all(out, ec) == static_cast<std::uintmax_t>(-1))
    throw Error(out.string() + ": cannot remove the earlier " + what_ + " (" + ec.message() + ")");
  fs::rename(path_, out, ec);
  if (ec) throw Error(out.string() + ": cannot move the finished " + what_ + " into place (" + ec.message() + ")");
  moved_ = true;
}

}  // namespace vprbench
