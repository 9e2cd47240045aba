#include "vprbench/io/atomic_file.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

#include "vprbench/core/error.h"

namespace vprbench {

namespace {
const std::string kTemporaryMark = ".tmp.";

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}
}  // namespace

bool is_temporary_file(const std::filesystem::path& file) {
  // <name>.tmp.<pid>.<random>
  const std::string name = file.filename().string();
  const auto mark = name.rfind(kTemporaryMark);
  if (mark == std::string::npos || mark == 0) return false;
  const std::string tail = name.substr(mark + kTemporaryMark.size());
  const auto dot = tail.find('.');
  return dot != std::string::npos && all_digits(tail.substr(0, dot)) && all_digits(tail.substr(dot + 1));
}

std::size_t remove_temporary_files(const std::filesystem::path& folder) {
  std::size_t removed = 0;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(folder, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    std::error_code file_ec;
    if (it->is_regular_file(file_ec) && is_temporary_file(it->path()) && std::filesystem::remove(it->path(), file_ec))
      ++removed;
  }
  return removed;
}

void write_file_atomically(const std::filesystem::path& file, std::string_view contents) {
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) throw Error(file.parent_path().string() + ": cannot create folder (" + ec.message() + ")");
  const auto temp =
      file.string() + kTemporaryMark + std::to_string(::getpid()) + "." + std::to_string(std::random_device{}());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(file.string() + ": cannot write (cannot create " + temp + ")");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      std::filesystem::remove(temp, ec);
      throw Error(file.string() + ": write failed (disk full?)");
    }
  }
  std::filesystem::rename(temp, file, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw Error(file.string() + ": cannot move the finished file into place");
  }
}

}  // namespace vprbench
