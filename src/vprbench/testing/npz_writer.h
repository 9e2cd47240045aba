#pragma once
// Writes .npy and .npz files byte by byte for tests that must run without Python: every dtype a reader
// accepts (float16 included, which write_npy does not write), and .npz archives stored like np.savez or
// deflated like np.savez_compressed.
#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace vprbench::testing {

// An NPY v1.0 file holding `bytes` bytes of `data` (C order, already in the byte order of `descr`) as
// dtype `descr` ("<f2", "<f4", ">i8", ...) of `shape`.
std::string npy_file_bytes(const std::string& descr, const std::vector<std::size_t>& shape, const void* data,
                           std::size_t bytes);

// A zip archive of `members` (member name, e.g. "query.npy", and its bytes) through libarchive: stored
// (np.savez) or deflated (`compressed`, np.savez_compressed).
void write_npz(const std::filesystem::path& file, const std::vector<std::pair<std::string, std::string>>& members,
               bool compressed);

}  // namespace vprbench::testing
