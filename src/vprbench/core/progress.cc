#include "vprbench/core/progress.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "vprbench/core/error.h"
#include "vprbench/core/stderr_lock.h"

namespace vprbench {

namespace {

constexpr const char* kIntervalVariable = "VPRBENCH_PROGRESS_INTERVAL_S";

}  // namespace

ProgressStyle ProgressStyle::for_stderr(bool enabled) {
  ProgressStyle style;
  style.enabled = enabled;
  style.tty = isatty(fileno(stderr)) != 0;
  style.min_interval_s = style.tty ? 0.2 : 5.0;
  if (const char* text = std::getenv(kIntervalVariable); text && *text) {
    char* end = nullptr;
    errno = 0;
    const double seconds = std::strtod(text, &end);
    if (errno || *end || !std::isfinite(seconds) || seconds < 0)
      throw Error(std::string(kIntervalVariable) + ": expected a number of seconds >= 0, got '" + text + "'");
    style.min_interval_s = seconds;
  }
  return style;
}

Progress::Progress(std::string label, std::string unit, std::size_t total, ProgressStyle style)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      style_(style),
      start_(std::chrono::steady_clock::now()),
      // No line before the first interval: a step that ends quickly prints only its closing line, and
      // an error in the first seconds stays the only line on stderr.
      next_print_s_(style.min_interval_s) {}

Progress::~Progress() {
  std::lock_guard lock(stderr_mutex());
  if (line_open_) std::fputc('\n', style_.out);
}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::advance(std::size_t items) {
  done_.fetch_add(items);
  if (!style_.enabled) return;
  const double now = elapsed_s();
  if (now < next_print_s_.load()) return;
  // One printer at a time; a worker that finds the lock taken goes back to work instead of waiting.
  std::unique_lock lock(stderr_mutex(), std::try_to_lock);
  if (!lock.owns_lock() || now < next_print_s_.load() || finished_) return;
  next_print_s_.store(now + style_.min_interval_s);
  print(done_.load(), now, false);
}

void Progress::finish() {
  if (!style_.enabled) return;
  std::lock_guard lock(stderr_mutex());
  if (finished_) return;
  finished_ = true;
  print(done_.load(), elapsed_s(), true);
}

void Progress::print(std::size_t done, double elapsed, bool final) {
  // On a terminal: back to the line's start, and clear what a longer earlier line left (\033[K).
  const char* start = style_.tty ? "\r" : "";
  const char* end = !style_.tty ? "\n" : final ? "\033[K\n" : "\033[K";
  if (final) {
    std::fprintf(style_.out, "%s%s done: %zu %s in %.1f s%s", start, label_.c_str(), done, unit_.c_str(), elapsed, end);
  } else {
    const std::size_t percent = total_ ? done * 100 / total_ : 100;
    std::fprintf(style_.out, "%s%s %zu/%zu %s (%zu%%, %.1f s)%s", start, label_.c_str(), done, total_, unit_.c_str(),
                 percent, elapsed, end);
  }
  std::fflush(style_.out);
  line_open_ = style_.tty && !final;
}

}  // namespace vprbench
