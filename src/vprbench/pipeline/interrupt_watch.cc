#include "vprbench/pipeline/interrupt_watch.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <unistd.h>

#include "vprbench/core/error.h"

namespace vprbench::pipeline {

namespace {

int g_pipe[2] = {-1, -1};
std::atomic<int> g_signals{0};
std::atomic<bool> g_watching{false};

extern "C" void on_signal_handler(int signal) {
  if (g_signals.fetch_add(1) > 0) _exit(128 + signal);  // second signal: the user insists
  const unsigned char byte = static_cast<unsigned char>(signal);
  const int saved = errno;
  [[maybe_unused]] const auto written = ::write(g_pipe[1], &byte, 1);
  errno = saved;
}

}  // namespace

bool interrupt_pending() { return g_watching.load() && g_signals.load() > 0; }

const char* signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal";
}

InterruptWatch::InterruptWatch(std::function<void(int)> on_signal) {
  if (::pipe2(g_pipe, O_CLOEXEC) != 0)
    throw Error(std::string("cannot create the signal pipe: ") + std::strerror(errno));
  g_signals = 0;
  watcher_ = std::thread([on_signal = std::move(on_signal)] {
    unsigned char byte = 0;
    while (true) {
      const auto n = ::read(g_pipe[0], &byte, 1);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0 || byte == 0) return;  // 0: the destructor asks us to stop
      on_signal(byte);
    }
  });
  struct sigaction action {};
  action.sa_handler = on_signal_handler;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &old_int_);
  sigaction(SIGTERM, &action, &old_term_);
  g_watching = true;
}

InterruptWatch::~InterruptWatch() {
  g_watching = false;
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
  const unsigned char stop = 0;
  [[maybe_unused]] const auto written = ::write(g_pipe[1], &stop, 1);
  if (watcher_.joinable()) watcher_.join();
  ::close(g_pipe[0]);
  ::close(g_pipe[1]);
  g_pipe[0] = g_pipe[1] = -1;
}

}  // namespace vprbench::pipeline
