#pragma once
// A small HTTP server on 127.0.0.1 for the downloader's tests (/usr/bin/python3, started and stopped by the
// test): it serves a folder with HTTP Range support, and a path under /drop/ sends the first response only
// half-way before closing the connection, as a flaky network would, and one under /norange/ ignores Range
// (answers 200 with the whole file), as some servers do. Every request is logged (path and Range
// header) so that a test can check that a resume asked for the right bytes. Nothing but 127.0.0.1 is touched.
#include <sys/types.h>
#include <filesystem>
#include <string>
#include <vector>

namespace vprbench::testing {

class LocalHttpServer {
 public:
  // Serves `root` on a free port (bound to port 0 by the server). Throws std::runtime_error when python3 is
  // missing or the server does not come up within 10 s.
  LocalHttpServer(const std::filesystem::path& root, const std::filesystem::path& scratch);
  ~LocalHttpServer();  // stops the server (SIGTERM, then waits for it)
  LocalHttpServer(const LocalHttpServer&) = delete;
  LocalHttpServer& operator=(const LocalHttpServer&) = delete;

  // "http://127.0.0.1:PORT/" + path
  std::string url(const std::string& path) const;
  // One line per request: "GET /path range=bytes=N-" (range=none without a Range header).
  std::vector<std::string> requests() const;

  static bool available();  // /usr/bin/python3 exists

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  std::filesystem::path log_;
};

// Writes archives with python's tarfile into `dir` (independently of libarchive, which the code under test
// uses): good.tar.gz (a small dataset with a 256 KiB file and an inside symlink), truncated.tar.gz (its first
// 60%), traversal.tar.gz (../evil.txt), absolute.tar.gz (an absolute path under dir), symlink-out.tar.gz,
// hardlink-out.tar.gz; and good.tar.gz.sha256 (hashlib's digest). Throws std::runtime_error on failure.
void write_test_archives(const std::filesystem::path& dir);

}  // namespace vprbench::testing
