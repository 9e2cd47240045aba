#pragma once
// SIGINT and SIGTERM during `vprbench eval`: instead of dying mid-write, the process hands the signal to a
// watcher thread that runs `on_signal` (which records what completed and exits). The signal handler itself
// only writes the signal number to a pipe (async-signal-safe); a second signal while the first is handled
// exits at once with 128 + signal.
#include <functional>
#include <thread>

#include "vprbench/core/error.h"

#include <signal.h>

namespace vprbench::pipeline {

class InterruptWatch {
 public:
  // `on_signal(signal)` runs on the watcher thread; it should not return (it exits the process).
  explicit InterruptWatch(std::function<void(int)> on_signal);
  ~InterruptWatch();  // restores the previous handlers
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;

 private:
  std::thread watcher_;
  struct sigaction old_int_ {
  }, old_term_{};
};

// True once a signal has reached the InterruptWatch in force (false when none is): long work that runs
// under a watch which does not exit (EvaluateOptions::exit_on_interrupt false) checks it to stop early.
bool interrupt_pending();

// What evaluate() throws, after recording the interruption, when EvaluateOptions::exit_on_interrupt is false
// (the Python module turns it into KeyboardInterrupt). The message is the CLI's line.
class RunInterrupted : public Error {
 public:
  using Error::Error;
};

// "SIGINT", "SIGTERM", or "signal N".
const char* signal_name(int signal);

}  // namespace vprbench::pipeline
