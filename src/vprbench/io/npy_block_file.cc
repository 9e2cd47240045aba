#include "vprbench/io/npy_block_file.h"

#include <cstring>
#include <random>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"

namespace vprbench {

NpyBlockFile::NpyBlockFile(std::filesystem::path file, std::size_t rows, std::size_t cols)
    : file_(std::move(file)), rows_(rows), cols_(cols) {
  std::error_code ec;
  if (file_.has_parent_path()) std::filesystem::create_directories(file_.parent_path(), ec);
  if (ec) throw Error(file_.parent_path().string() + ": cannot create folder (" + ec.message() + ")");
  // The temporary name write_file_atomically uses, so that an interrupted run's leftovers are cleaned the same way.
  temp_ = file_.string() + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(std::random_device{}());
  const std::string header = npy_v1_header("<f4", {rows, cols}, file_.string());
  header_ = header.size();
  bytes_ = header_ + rows * cols * sizeof(float);
  fd_ = ::open(temp_.c_str(), O_RDWR | O_CREAT | O_TRUNC, 0644);
  if (fd_ < 0) throw Error(file_.string() + ": cannot write (cannot create " + temp_ + ")");
  if (::ftruncate(fd_, static_cast<off_t>(bytes_)) != 0) {
    ::close(fd_);
    std::filesystem::remove(temp_, ec);
    throw Error(file_.string() + ": cannot make a file of " + std::to_string(bytes_) + " bytes (disk full?)");
  }
  void* map = ::mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, 0);
  if (map == MAP_FAILED) {
    ::close(fd_);
    std::filesystem::remove(temp_, ec);
    throw Error(file_.string() + ": cannot map the file for writing");
  }
  map_ = static_cast<char*>(map);
  std::memcpy(map_, header.data(), header_);
}

void NpyBlockFile::write_block(std::size_t r0, std::size_t r1, std::size_t c0, std::size_t c1, const double* block,
                               std::size_t ld) {
  if (r1 > rows_ || c1 > cols_ || !map_) throw Error(file_.string() + ": block outside the matrix");
  float* data = reinterpret_cast<float*>(map_ + header_);
  for (std::size_t r = r0; r < r1; ++r) {
    const double* in = block + (r - r0) * ld;
    float* out = data + r * cols_ + c0;
    for (std::size_t c = 0; c < c1 - c0; ++c) out[c] = static_cast<float>(in[c]);
  }
}

void NpyBlockFile::unmap() {
  if (map_) ::munmap(map_, bytes_);
  map_ = nullptr;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void NpyBlockFile::commit() {
  const bool synced = map_ && ::msync(map_, bytes_, MS_SYNC) == 0;
  unmap();
  std::error_code ec;
  if (!synced) {
    std::filesystem::remove(temp_, ec);
    throw Error(file_.string() + ": write failed (disk full?)");
  }
  std::filesystem::rename(temp_, file_, ec);
  if (ec) {
    std::filesystem::remove(temp_, ec);
    throw Error(file_.string() + ": cannot move the finished file into place");
  }
  committed_ = true;
}

NpyBlockFile::~NpyBlockFile() {
  unmap();
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

}  // namespace vprbench
