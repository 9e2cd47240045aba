#include "vprbench/io/atomic_file.h"

#include <fstream>
#include <random>

#include <unistd.h>

#include "vprbench/core/error.h"

namespace vprbench {

void write_file_atomically(const std::filesystem::path& file, std::string_view contents) {
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) throw Error(file.parent_path().string() + ": cannot create folder (" + ec.message() + ")");
  const auto temp = file.string() + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(std::random_device{}());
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
