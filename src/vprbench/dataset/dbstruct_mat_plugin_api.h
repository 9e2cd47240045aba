#pragma once
// The boundary between vprbench and its MAT-file plugin (libvprbench_mat.so, dbstruct_mat_plugin.cc). libmatio
// and HDF5 bring some thirty shared libraries (libcurl, GnuTLS, Kerberos, ...) that would cost every command
// about 10 ms of start-up, while only a dataset with a NetVLAD dbStruct .mat reads one. So they are linked into
// the plugin alone, which dbstruct_mat.cc dlopens the first time a .mat file is read. Both sides are built by
// the same CMake project with the same compiler: DbStruct and std::string cross the boundary as they are; no
// exception does (its text comes back in `error`).
#include <filesystem>
#include <string>

#include "vprbench/dataset/dbstruct_mat.h"

namespace vprbench {

// Bumped whenever the table below changes, so that a stale plugin is refused rather than called.
inline constexpr int kDbStructMatPluginAbi = 1;
inline constexpr const char* kDbStructMatPluginFile = "libvprbench_mat.so";

struct DbStructMatPluginApi {
  int abi = kDbStructMatPluginAbi;
  // read_dbstruct_mat's work: true with *out filled, or false with the one-line error (naming the file) in *error.
  bool (*read)(const std::filesystem::path& file, DbStruct* out, std::string* error) = nullptr;
};

}  // namespace vprbench

// The plugin's one exported symbol.
extern "C" const vprbench::DbStructMatPluginApi* vprbench_dbstruct_mat_plugin_api();
