#include "vprbench/core/plugin_paths.h"

#include <dlfcn.h>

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
#ifdef VPRBENCH_PLUGIN_BUILD_DIR
  paths.push_back(std::filesystem::path(VPRBENCH_PLUGIN_BUILD_DIR) / search.file_name);
#endif
  return paths;
}

PluginApiLookup load_plugin_api(const PluginSearch& search, const char* entry_symbol, int abi) {
  PluginApiLookup out;
  const auto note = [&](const std::filesystem::path& path, const std::string& why) {
    out.tried.append(out.tried.empty() ? "" : "; ").append(path.string()).append(": ").append(why);
  };
  for (const auto& path : plugin_candidates(search)) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      note(path, "not found");
      continue;
    }
    out.found_any = true;
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* error = dlerror();
      note(path, error ? error : "cannot be loaded");
      continue;
    }
    auto* entry = reinterpret_cast<const void* (*)()>(dlsym(handle, entry_symbol));
    const void* api = entry ? entry() : nullptr;
    if (api && *static_cast<const int*>(api) == abi) {
      out.api = api;
      return out;
    }
    note(path, api ? "another plugin version (rebuild)" : std::string("no ").append(entry_symbol));
  }
  return out;
}

LoadedPlugin load_plugin(const PluginSearch& search, const char* entry_symbol, int abi, const char* what) {
  const PluginApiLookup found = load_plugin_api(search, entry_symbol, abi);
  LoadedPlugin out;
  out.api = found.api;
  if (!found.api)
    out.why_not = std::string("the plugin ")
                      .append(search.file_name)
                      .append(" (")
                      .append(what)
                      .append("), which could not be loaded: ")
                      .append(found.tried)
                      .append(" (set ")
                      .append(search.env_var)
                      .append("=FILE)");
  return out;
}

}  // namespace vprbench
