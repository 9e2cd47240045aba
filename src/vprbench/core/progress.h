#pragma once
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <string>

namespace vprbench {

// How progress is shown. On a terminal one line is rewritten in place (\r); anywhere else (a log file, a
// pipe, a batch job) a plain line is printed every few seconds, so that the log of a long run shows life.
struct ProgressStyle {
  bool enabled = true;
  bool tty = false;
  double min_interval_s = 5.0;  // at most one line per interval (the last line is always printed)
  std::FILE* out = stderr;

  // stderr's style: a terminal or not (isatty); 0.2 s between updates on a terminal and 5 s otherwise,
  // or $VPRBENCH_PROGRESS_INTERVAL_S seconds when set (tests set 0 to see every step). Throws
  // vprbench::Error when that variable is not a number of seconds >= 0.
  static ProgressStyle for_stderr(bool enabled);
};

// The progress of one long step ("hog: encoding", 2000 images). Thread-safe: workers call advance() as
// items finish; whichever call finds the interval passed prints the line, under stderr_mutex().
//   in progress: "hog: encoding 512/2000 images (25%, 12.3 s)"
//   finish():    "hog: encoding done: 2000 images in 40.1 s"
class Progress {
 public:
  Progress(std::string label, std::string unit, std::size_t total, ProgressStyle style);
  // Ends a half-written terminal line, so that what follows (an error) starts on a line of its own.
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(std::size_t items = 1);
  // Prints the closing line (always, whatever the interval) and ends the terminal line.
  void finish();
  std::size_t done() const { return done_.load(); }

 private:
  double elapsed_s() const;
  void print(std::size_t done, double elapsed, bool final);  // call with stderr_mutex() held

  std::string label_, unit_;
  std::size_t total_;
  ProgressStyle style_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<std::size_t> done_{0};
  std::atomic<double> next_print_s_;
  bool line_open_ = false;  // a terminal line without its newline yet (guarded by stderr_mutex())
  bool finished_ = false;
};

}  // namespace vprbench
