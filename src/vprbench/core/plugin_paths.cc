#include "vprbench/core/plugin_paths.h"

#include <cstdlib>
#include <system_error>

namespace vprbench {

std::vector<std::filesystem::path> plugin_candidates(const PluginSearch& search) {
  std::vector<std::filesystem::path> paths;
  if (const char* env = std::getenv(search.env_var); env && *env) {
    if (search.env_only) return {env};
    paths.emplace_back(env);
  }
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) paths.push_back(exe.parent_path() / search.file_name);
  if (search.build_dir) paths.push_back(std::filesystem::path(search.build_dir) / search.file_name);
  return paths;
}

}  // namespace vprbench
