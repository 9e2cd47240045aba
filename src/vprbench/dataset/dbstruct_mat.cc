// read_dbstruct_mat through the MAT-file plugin (dbstruct_mat_plugin_api.h), dlopened the first time a .mat
// file is read.
#include "vprbench/dataset/dbstruct_mat.h"

#include <mutex>

#include "vprbench/core/error.h"
#include "vprbench/core/plugin_paths.h"
#include "vprbench/dataset/dbstruct_mat_plugin_api.h"

namespace vprbench {
namespace {

struct LoadedMatPlugin {
  const DbStructMatPluginApi* api = nullptr;
  std::string why_not;  // when api is null: the paths tried and what went wrong
};

// $VPRBENCH_MAT_PLUGIN (that file only), or beside the executable, or in the build folder (core/plugin_paths.h).
const LoadedMatPlugin& mat_plugin() {
  static const LoadedMatPlugin loaded = [] {
#ifdef VPRBENCH_MAT_PLUGIN_DIR
    const char* build_dir = VPRBENCH_MAT_PLUGIN_DIR;
#else
    const char* build_dir = nullptr;
#endif
    const PluginApiLookup found =
        load_plugin_api({"VPRBENCH_MAT_PLUGIN", kDbStructMatPluginFile, build_dir, /*env_only=*/true},
                        "vprbench_dbstruct_mat_plugin_api", kDbStructMatPluginAbi);
    LoadedMatPlugin out;
    out.api = static_cast<const DbStructMatPluginApi*>(found.api);
    if (!out.api)
      out.why_not = std::string("the plugin ")
                        .append(kDbStructMatPluginFile)
                        .append(" (libmatio and HDF5), which could not be loaded: ")
                        .append(found.tried)
                        .append(" (set VPRBENCH_MAT_PLUGIN=FILE)");
    return out;
  }();
  return loaded;
}

}  // namespace

DbStruct read_dbstruct_mat(const std::filesystem::path& file) {
  const LoadedMatPlugin& plugin = mat_plugin();
  if (!plugin.api) throw Error(file.string() + ": reading a .mat file needs " + plugin.why_not);
  DbStruct out;
  std::string error;
  if (!plugin.api->read(file, &out, &error)) throw Error(error);
  return out;
}

}  // namespace vprbench
