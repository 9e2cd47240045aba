#pragma once
// Where a dlopened plugin of vprbench may be (libvprbench_torch.so, libvprbench_imgcodecs.so), in order:
// the file named by an environment variable, beside the running executable (the build folder's vprbench and
// vprbench_tests), and the build folder CMake configured (the Python module, a bench).
#include <filesystem>
#include <string>
#include <vector>

namespace vprbench {

struct PluginSearch {
  const char* env_var;    // e.g. "VPRBENCH_TORCH_PLUGIN"
  const char* file_name;  // e.g. "libvprbench_torch.so"
  const char* build_dir;  // the configured build folder, or nullptr
  bool env_only = false;  // when the variable is set: that file only, not the other places too
};

std::vector<std::filesystem::path> plugin_candidates(const PluginSearch& search);

}  // namespace vprbench
