#pragma once
// Downloading one URL into a partial file with libcurl, resuming with an HTTP Range request from the bytes
// already there, whether they come from an earlier attempt of this run or from an earlier run.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace vprbench::catalogue {

struct FetchOptions {
  int max_attempts = 5;        // an interrupted transfer is resumed up to this many times in all
  bool progress = true;        // a core/progress.h line on stderr
  std::string progress_label;  // "download Corridor"
  long connect_timeout_s = 30;
  long stall_timeout_s = 60;                     // a transfer slower than 1 byte/s for this long counts as interrupted
  std::function<void(const std::string&)> note;  // one-line notes (a resume); stderr when empty
};

struct FetchResult {
  std::uint64_t bytes = 0;  // the size of the finished file
  int attempts = 0;
  std::uint64_t resumed_from = 0;  // the largest offset a Range request asked for (0: none)
};

// Appends the rest of `url` to `part_file` (created when absent). A server that ignores the Range header
// (200 instead of 206) makes the file start again from zero (one more attempt); 416 on a non-empty file means it was
// complete. Throws vprbench::Error with one line naming the URL and what failed (HTTP status, curl's reason).
FetchResult fetch_resumable(const std::string& url, const std::filesystem::path& part_file,
                            const FetchOptions& options);

}  // namespace vprbench::catalogue
