// Helpers of the naming layouts (entries.h).
#include <algorithm>
#include <system_error>

#include "vprbench/core/error.h"
#include "vprbench/dataset/variations/layouts/entries.h"

namespace vprbench {

namespace fs = std::filesystem;

std::vector<std::string> subfolder_names(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    std::error_code kind_error;
    if (it->is_directory(kind_error)) names.push_back(it->path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string padded(int value, int width) {
  std::string digits = std::to_string(value);
  if (static_cast<int>(digits.size()) < width) digits.insert(0, static_cast<std::size_t>(width) - digits.size(), '0');
  return digits;
}

void require_folder(const fs::path& dir, const std::string& name, const std::string& why) {
  std::error_code error;
  if (!fs::is_directory(dir / name, error)) throw Error((dir / name).string() + ": " + why);
}

}  // namespace vprbench
