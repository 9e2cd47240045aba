#pragma once
// The writing side of io/pickle.h: numpy object arrays as pickle protocol 2, in the form Python 2's numpy wrote
// VPR-Bench's ground_truth_new.npy. The only globals it names are numpy.core.multiarray._reconstruct,
// numpy.ndarray and numpy.dtype, so that vprbench's restricted unpickler and any numpy load it.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/io/pickle.h"

namespace vprbench {

// The pickle of a C-order numpy object array of `shape` whose elements are `items` (C order; their count is
// the product of `shape`). Elements may be None, bool, int, float, str (ASCII or UTF-8), or lists and tuples of
// those; anything else (bytes, dicts, nested arrays) throws vprbench::Error naming `name`.
std::string pickle_object_array(const std::vector<std::size_t>& shape, const std::vector<PyValue>& items,
                                const std::string& name);

// Writes that array as an NPY v1.0 file (dtype |O), atomically; `np.load(file, allow_pickle=True)` reads it.
void write_npy_object_array(const std::filesystem::path& file, const std::vector<std::size_t>& shape,
                            const std::vector<PyValue>& items);

}  // namespace vprbench
