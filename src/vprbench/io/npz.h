#pragma once
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "vprbench/io/npy.h"

namespace vprbench {

// The arrays of a .npz file: numpy's np.savez / np.savez_compressed, a zip archive of .npy members.
struct NpzArchive {
  std::vector<std::string> names;          // every array, as np.load names it (member name less ".npy"), in order
  std::map<std::string, NpyArray> arrays;  // the arrays that were read (see read_npz's `wanted`)
};

// Reads `file` through libarchive: members stored (np.savez) or deflated (np.savez_compressed), zip64
// headers included. Only the arrays whose name `wanted` accepts are decoded (all when `wanted` is empty); the
// others are just listed, so a bundle's big unused arrays cost no memory. Throws vprbench::Error
// "<file>: <problem>" when the file is not a readable zip, and "<file>: array '<name>': <problem>" for a
// member that is not a good .npy (read as parse_npy does, with `allow_objects`).
NpzArchive read_npz(const std::filesystem::path& file, const std::function<bool(const std::string&)>& wanted = {},
                    bool allow_objects = false);

}  // namespace vprbench
