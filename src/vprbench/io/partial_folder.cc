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
