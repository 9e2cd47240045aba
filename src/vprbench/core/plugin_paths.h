#pragma once
// Where a dlopened plugin of vprbench may be (libvprbench_torch.so, libvprbench_imgcodecs.so,
// libvprbench_mat.so, libvprbench_http.so), in order: the file named by an environment variable, beside the
// running executable (the build folder's vprbench and vprbench_tests), and the build folder CMake configured (the
// Python module, a bench); and loading one.
#include <filesystem>
#include <string>
#include <vector>

namespace vprbench {

// Every plugin is built into the one build folder CMake configured (VPRBENCH_PLUGIN_BUILD_DIR, set for core), so
// that is the last place looked in for each.
struct PluginSearch {
  const char* env_var;    // e.g. "VPRBENCH_TORCH_PLUGIN"
  const char* file_name;  // e.g. "libvprbench_torch.so"
  bool env_only = false;  // when the variable is set: that file only, not the other places too
};

std::vector<std::filesystem::path> plugin_candidates(const PluginSearch& search);

// The API table of the first candidate of `search` that is a file, dlopens (RTLD_LOCAL), exports `entry_symbol`
// (a function returning a pointer to a struct whose first member is `int abi`) and whose table has ABI version
// `abi`. Otherwise api is null, and `tried` lists each candidate with what went wrong ("PATH: not found; PATH:
// <dlerror>"), found_any whether any candidate was a file.
struct PluginApiLookup {
  const void* api = nullptr;
  std::string tried;
  bool found_any = false;
};
PluginApiLookup load_plugin_api(const PluginSearch& search, const char* entry_symbol, int abi);

// load_plugin_api with the one-line reason a caller puts after its own words ("X: downloading needs ..."):
// why_not = "the plugin FILE (WHAT), which could not be loaded: TRIED (set ENV_VAR=FILE)"; empty when loaded.
struct LoadedPlugin {
  const void* api = nullptr;
  std::string why_not;
};
LoadedPlugin load_plugin(const PluginSearch& search, const char* entry_symbol, int abi, const char* what);

}  // namespace vprbench
