#pragma once
// Wall time per phase of a command, for profiling end to end (bench/e2e_corridor.sh): with VPRBENCH_PHASES
// set in the environment, each PhaseTimer prints "vprbench phase: NAME SECONDS" to stderr when it ends, and
// log_phase prints one such line; without it they do nothing (one getenv, cached).
#include <chrono>
#include <string>
#include <utility>

namespace vprbench {

bool phase_log_enabled();
void log_phase(const std::string& name, double seconds);

// Seconds from the exec of this process to now, from the kernel's start time of the process (10 ms ticks): the
// CLI logs it on entering main as the start-up phase (dynamic loading and static initialisers).
double seconds_since_process_start();

class PhaseTimer {
 public:
  explicit PhaseTimer(std::string name) : name_(std::move(name)), start_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() {
    if (phase_log_enabled())
      log_phase(name_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  std::string name_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace vprbench
