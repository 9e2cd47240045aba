#pragma once
// A float32 (rows, cols) .npy written block by block into a memory-mapped file, so that a score matrix that is
// never held in memory can still be saved (--save-scores: docs/search.md). The file is the one write_npy writes
// (NPY v1.0, '<f4', C order); it is built under a temporary name and renamed into place by commit().
#include <cstddef>
#include <filesystem>
#include <string>

namespace vprbench {

class NpyBlockFile {
 public:
  // Creates the temporary file at its full size and maps it. Throws vprbench::Error naming `file`.
  NpyBlockFile(std::filesystem::path file, std::size_t rows, std::size_t cols);
  ~NpyBlockFile();  // without commit(): the temporary file is removed
  NpyBlockFile(const NpyBlockFile&) = delete;
  NpyBlockFile& operator=(const NpyBlockFile&) = delete;

  // Rows [r0, r1) x columns [c0, c1) from `block` (row stride ld), as float32. Blocks of different rows may be
  // written at once.
  void write_block(std::size_t r0, std::size_t r1, std::size_t c0, std::size_t c1, const double* block, std::size_t ld);
  // Unmaps, and renames the finished file into place.
  void commit();

 private:
  void unmap();
  std::filesystem::path file_;
  std::string temp_;
  std::size_t rows_, cols_, header_ = 0, bytes_ = 0;
  int fd_ = -1;
  char* map_ = nullptr;
  bool committed_ = false;
};

}  // namespace vprbench
