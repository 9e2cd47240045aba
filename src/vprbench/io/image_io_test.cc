// Reading an image: each way it can fail is one error naming the file and its true cause; a truncated
// image is refused or, when allowed, decoded with the damage said; an oversized one is refused from its
// header.
#include "vprbench/io/image_io.h"

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include <opencv2/imgcodecs.hpp>

#include "vprbench/core/error.h"
#include "vprbench/testing/blank_png.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;

std::string error_of(const fs::path& file, const ImageReadOptions& options = {}) {
  try {
    read_image(file, options);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

fs::path write_jpeg(const fs::path& file) {
  cv::Mat image(120, 160, CV_8UC3);
  cv::randu(image, 0, 256);
  EXPECT_TRUE(cv::imwrite(file.string(), image));
  return file;
}

void truncate_to(const fs::path& file, std::uintmax_t size) { fs::resize_file(file, size); }

class ImageRead : public ::testing::Test {
 protected:
  testing::TempDir dir;
};

TEST_F(ImageRead, TruncatedJpegIsRefusedNamingTheFile) {
  const fs::path file = write_jpeg(dir.path() / "5.jpg");
  truncate_to(file, 700);
  ::testing::internal::CaptureStderr();
  const std::string error = error_of(file);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");  // no libjpeg "Premature end of JPEG file"
  EXPECT_EQ(error.rfind(file.string() + ": truncated JPEG: ", 0), 0u) << error;
  EXPECT_NE(error.find("(700 bytes)"), std::string::npos) << error;
  EXPECT_NE(error.find("--allow-damaged-images"), std::string::npos) << error;
}

TEST_F(ImageRead, TruncatedJpegIsDecodedWhenAllowedAndSaysSoQuietly) {
  const fs::path file = write_jpeg(dir.path() / "5.jpg");
  truncate_to(file, 700);
  ImageReadOptions options;
  options.allow_damaged = true;
  ::testing::internal::CaptureStderr();
  const DecodedImage image = read_image(file, options);
  // libjpeg's own line, without a file name, is kept out of the way: the run's warning names the file.
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(image.bgr.cols, 160);
  EXPECT_EQ(image.bgr.rows, 120);
  EXPECT_EQ(image.damage.rfind("truncated JPEG: ", 0), 0u) << image.damage;
}

TEST_F(ImageRead, TruncatedPngIsRefused) {
  const fs::path file = dir.path() / "1.png";
  cv::Mat image(50, 60, CV_8UC3);
  cv::randu(image, 0, 256);
  cv::imwrite(file.string(), image);
  truncate_to(file, fs::file_size(file) / 2);
  EXPECT_EQ(error_of(file).rfind(file.string() + ": truncated PNG: ", 0), 0u) << error_of(file);
}

TEST_F(ImageRead, WholeImagesDecodeAsImreadDoes) {
  // read_image decodes from the bytes it read (imdecode): the same pixels as cv::imread.
  const fs::path file = write_jpeg(dir.path() / "0.jpg");
  const DecodedImage image = read_image(file, {});
  EXPECT_EQ(image.damage, "");
  EXPECT_EQ(cv::norm(image.bgr, cv::imread(file.string(), cv::IMREAD_COLOR), cv::NORM_INF), 0.0);
}

TEST_F(ImageRead, SharedCorridorImagesDecodeAsImreadDoes) {
  VPRBENCH_REQUIRE_SHARED(query, "datasets/corridor/query");
  for (const char* name : {"0.jpg", "50.jpg", "110.jpg"}) {
    const fs::path file = query / name;
    EXPECT_EQ(cv::norm(read_image_bgr(file), cv::imread(file.string(), cv::IMREAD_COLOR), cv::NORM_INF), 0.0) << file;
  }
}

TEST_F(ImageRead, OversizedImageIsRefusedFromItsHeader) {
  // 25000 x 25000 decodes to 1.9 GB; the file is about 500 KB, and the refusal comes before decoding.
  const fs::path file = dir.path() / "3.png";
  testing::write_blank_png(file, 25000, 25000);
  EXPECT_EQ(error_of(file), file.string() +
                                ": image is 25000 x 25000 (625000000 pixels), over the limit of 100000000 pixels "
                                "(vprbench eval --max-image-pixels N raises it)");
  ImageReadOptions small;
  small.max_pixels = 100 * 99;
  testing::write_blank_png(file, 100, 100);
  EXPECT_NE(error_of(file, small).find("100 x 100 (10000 pixels), over the limit of 9900 pixels"), std::string::npos);
  small.max_pixels = 100 * 100;
  EXPECT_EQ(read_image(file, small).bgr.cols, 100);
}

TEST_F(ImageRead, EachOpenFailureSaysItsCause) {
  EXPECT_EQ(error_of(dir.path() / "missing.jpg"),
            (dir.path() / "missing.jpg").string() + ": image file does not exist");

  fs::create_directory(dir.path() / "5.jpg");
  EXPECT_EQ(error_of(dir.path() / "5.jpg"), (dir.path() / "5.jpg").string() + ": is a directory, not an image");

  fs::create_symlink("loop.jpg", dir.path() / "loop.jpg");
  EXPECT_EQ(error_of(dir.path() / "loop.jpg"),
            (dir.path() / "loop.jpg").string() +
                ": cannot open image: symbolic link loop (too many levels of symbolic links)");

  std::ofstream(dir.path() / "text.jpg") << "not an image\n";
  EXPECT_EQ(error_of(dir.path() / "text.jpg"),
            (dir.path() / "text.jpg").string() + ": not a JPEG, PNG or BMP image (its first bytes are none of theirs)");

  std::ofstream(dir.path() / "empty.png").flush();
  EXPECT_EQ(error_of(dir.path() / "empty.png"),
            (dir.path() / "empty.png").string() + ": empty file (0 bytes), not an image");
}

// The error for an unreadable file, as the user `nobody` sees it when the tests run as root (root reads
// any file, so a chmod 000 file cannot fail for root itself): a child process drops to nobody and
// reports the message through a pipe.
std::string error_as_unprivileged_user(const fs::path& file) {
  if (geteuid() != 0) return error_of(file);
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return "(pipe failed)";
  const pid_t pid = fork();
  if (pid == 0) {
    close(pipe_fds[0]);
    std::string message = "(cannot drop to nobody)";
    if (setgid(65534) == 0 && setuid(65534) == 0) message = error_of(file);
    (void)!write(pipe_fds[1], message.data(), message.size());
    _exit(0);
  }
  close(pipe_fds[1]);
  std::string message;
  char buffer[512];
  for (ssize_t n; (n = read(pipe_fds[0], buffer, sizeof buffer)) > 0;) message.append(buffer, static_cast<size_t>(n));
  close(pipe_fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return message;
}

TEST_F(ImageRead, UnreadableFileSaysPermissionDenied) {
  const fs::path file = write_jpeg(dir.path() / "2.jpg");
  fs::permissions(file, fs::perms::none);
  // Before: "cannot decode image (corrupt or unsupported format)".
  EXPECT_EQ(error_as_unprivileged_user(file), file.string() + ": cannot open image: permission denied");
}

}  // namespace
}  // namespace vprbench
