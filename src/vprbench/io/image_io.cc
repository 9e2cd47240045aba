#include "vprbench/io/image_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <vector>

#include "vprbench/core/error.h"
#include "vprbench/core/file_error.h"
#include "vprbench/core/stderr_lock.h"
#include "vprbench/io/image_codecs.h"
#include "vprbench/io/image_container.h"

namespace vprbench {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& problem) {
  throw Error(file.string() + ": " + problem);
}

// Closes a file descriptor at the end of the scope.
struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// The whole file, read with open/fstat/read so that a failure gives its true cause from errno (cv::imread
// says only "empty image" for a missing file, a directory and a permission problem alike).
std::vector<unsigned char> read_file_bytes(const std::filesystem::path& file) {
  // O_NONBLOCK: opening a FIFO named like an image must fail below, not wait for a writer.
  const FileDescriptor in{::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (in.fd < 0) {
    const std::error_code error(errno, std::generic_category());
    if (error == std::errc::no_such_file_or_directory) fail(file, "image file does not exist");
    fail(file, "cannot open image: " + describe_file_error(error));
  }
  struct stat info {};
  if (::fstat(in.fd, &info) != 0)
    fail(file, "cannot read image: " + describe_file_error({errno, std::generic_category()}));
  if (S_ISDIR(info.st_mode)) fail(file, "is a directory, not an image");
  if (!S_ISREG(info.st_mode)) fail(file, "is not a regular file, not an image");
  if (info.st_size == 0) fail(file, "empty file (0 bytes), not an image");
  if (info.st_size > INT_MAX) fail(file, "image file over 2 GB, more than the decoder takes");
  std::vector<unsigned char> bytes(static_cast<std::size_t>(info.st_size));
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(in.fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(file, "cannot read image: " + describe_file_error({errno, std::generic_category()}));
    if (n == 0) break;  // shrank while being read: the container check below sees what is there
    got += static_cast<std::size_t>(n);
  }
  bytes.resize(got);
  return bytes;
}

// Points stderr at /dev/null for a scope, under stderr_mutex(): decoding a file already known to be
// truncated makes libjpeg print "Premature end of JPEG file" without a file name, which the run's
// warning line replaces. Progress lines wait for the lock rather than vanish.
class SilencedStderr {
 public:
  SilencedStderr() : lock_(stderr_mutex()) {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~SilencedStderr() {
    std::fflush(stderr);
    if (saved_ < 0) return;
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
  }
  SilencedStderr(const SilencedStderr&) = delete;
  SilencedStderr& operator=(const SilencedStderr&) = delete;

 private:
  std::lock_guard<std::mutex> lock_;
  int saved_ = -1;
};

}  // namespace

DecodedImage read_image(const std::filesystem::path& file, const ImageReadOptions& options) {
  const std::vector<unsigned char> bytes = read_file_bytes(file);
  const ImageContainer container = inspect_image_container(bytes.data(), bytes.size());
  if (container.format.empty()) fail(file, "not a JPEG, PNG or BMP image (its first bytes are none of theirs)");
  const std::string size_text = " (" + std::to_string(bytes.size()) + " bytes)";
  if (container.width == 0 || container.height == 0) {
    if (!container.damage.empty()) fail(file, container.damage + size_text + ", before the image size");
    fail(file, "corrupt " + container.format + size_text + ": its header gives no image size");
  }
  // Before decoding: the decoder allocates the whole image first.
  const std::uint64_t pixels = container.width * container.height;
  if (pixels > options.max_pixels)
    fail(file, "image is " + std::to_string(container.width) + " x " + std::to_string(container.height) + " (" +
                   std::to_string(pixels) + " pixels), over the limit of " + std::to_string(options.max_pixels) +
                   " pixels (vprbench eval --max-image-pixels N raises it)");
  if (!container.damage.empty() && !options.allow_damaged)
    fail(file, container.damage + size_text + " (vprbench eval --allow-damaged-images decodes it anyway)");

  DecodedImage image;
  image.damage = container.damage;
  try {
    if (image.damage.empty()) {
      image.bgr = decode_image_bgr(bytes.data(), bytes.size());
    } else {
      const SilencedStderr quiet;
      image.bgr = decode_image_bgr(bytes.data(), bytes.size());
    }
  } catch (const Error& e) {
    fail(file, e.what());  // the plugin this file needs cannot be loaded
  }
  if (image.bgr.empty()) fail(file, "cannot decode " + container.format + " image (corrupt data)" + size_text);
  return image;
}

cv::Mat read_image_bgr(const std::filesystem::path& file) { return read_image(file, {}).bgr; }

}  // namespace vprbench
