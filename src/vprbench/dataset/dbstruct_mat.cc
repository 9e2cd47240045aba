// read_dbstruct_mat through the MAT-file plugin (dbstruct_mat_plugin_api.h), dlopened the first time a .mat
// file is read.
#include "vprbench/dataset/dbstruct_mat.h"

#include "vprbench/core/error.h"
#include "vprbench/core/plugin_paths.h"
#include "vprbench/dataset/dbstruct_mat_plugin_api.h"

namespace vprbench {
namespace {

// $VPRBENCH_MAT_PLUGIN (that file only), or beside the executable, or in the build folder (core/plugin_paths.h).
const LoadedPlugin& mat_plugin() {
  static const LoadedPlugin loaded =
      load_plugin({"VPRBENCH_MAT_PLUGIN", kDbStructMatPluginFile, /*env_only=*/true},
                  "vprbench_dbstruct_mat_plugin_api", kDbStructMatPluginAbi, "libmatio and HDF5");
  return loaded;
}

}  // namespace

DbStruct read_dbstruct_mat(const std::filesystem::path& file) {
  const LoadedPlugin& plugin = mat_plugin();
  if (!plugin.api) throw Error(file.string() + ": reading a .mat file needs " + plugin.why_not);
  DbStruct out;
  std::string error;
  if (!static_cast<const DbStructMatPluginApi*>(plugin.api)->read(file, &out, &error)) throw Error(error);
  return out;
}

}  // namespace vprbench
