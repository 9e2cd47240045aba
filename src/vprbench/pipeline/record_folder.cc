#include "vprbench/pipeline/record_folder.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"

namespace vprbench::pipeline {

namespace fs = std::filesystem;

namespace {

// What the lock file says about its holder: "PID 1234: vprbench eval ...".
std::string holder_of(const fs::path& lock_file) {
  std::ifstream in(lock_file);
  std::string pid, command;
  std::getline(in, pid);
  std::getline(in, command);
  if (pid.empty()) return "a process that has not written its PID yet";
  return "PID " + pid + (command.empty() ? "" : ": " + command);
}

bool has_entries_besides_lock(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename() != RecordFolder::lock_file_name()) return true;
  return false;
}

}  // namespace

RecordFolder::RecordFolder(const fs::path& dir, const std::string& command) : dir_(dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw Error(dir.string() + ": --out is a file, not a folder");
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir.string() + ": cannot create the output folder (" + ec.message() + ")");

  const fs::path lock_file = dir / lock_file_name();
  lock_fd_ = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw Error(lock_file.string() + ": cannot open the lock file (" + std::strerror(errno) + ")");
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const std::string holder = holder_of(lock_file);
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw Error(dir.string() + ": another vprbench run is writing to this folder (" + holder +
                "); wait for it to finish or choose another --out");
  }
  // Ours now: say who holds it, for the message a second run prints.
  const std::string who = std::to_string(::getpid()) + "\n" + command + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 || ::write(lock_fd_, who.data(), who.size()) != static_cast<ssize_t>(who.size()))
    throw Error(lock_file.string() + ": cannot write the lock file (" + std::strerror(errno) + ")");
  // Nobody else writes here while we hold the lock: temporary files are leftovers of an interrupted run.
  remove_temporary_files(dir);
}

RecordFolder::~RecordFolder() {
  watch_.reset();                        // restores the signal handlers before the lock goes
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock; the file stays, naming the last holder
}

bool RecordFolder::claim(const RecordFiles& files, OutputMode mode, bool force) {
  const fs::path main = dir_ / files.main;
  if (mode == OutputMode::kAppend && !files.appendable)
    throw Error(files.command +
                ": --append is not supported; --resume finishes an interrupted run, --force replaces one");
  switch (mode) {
    case OutputMode::kNew: {
      if (files.whole_folder && has_entries_besides_lock(dir_) && !force)
        throw Error(dir_.string() +
                    ": output folder is not empty; use --resume to finish an interrupted run there, --append to add "
                    "techniques or datasets to its results, or choose another --out");
      std::vector<fs::path> all{main};
      for (const auto& b : files.beside) all.push_back(dir_ / b);
      for (const auto& file : all) {
        if (!fs::exists(file)) continue;
        if (!force)
          throw Error(file.string() + ": " + files.what +
                      " is already there; use --force to replace it, --resume to finish an interrupted one, or "
                      "choose another --out");
        // Never leave the old record beside a new one that fails half-way.
        std::error_code ec;
        fs::remove(file, ec);
        if (ec) throw Error(file.string() + ": cannot remove the earlier file (" + ec.message() + ")");
      }
      return false;
    }
    case OutputMode::kResume:
      if (!fs::exists(main)) throw Error(main.string() + ": nothing to resume (no " + files.main.string() + ")");
      if (files.is_complete(main))
        throw Error(main.string() + ": " + files.what + " there is complete; " +
                    (files.whole_folder ? "use --append to add techniques or datasets" : "nothing to resume"));
      return true;
    case OutputMode::kAppend:
      if (!fs::exists(main)) throw Error(main.string() + ": nothing to append to (no " + files.main.string() + ")");
      if (!files.is_complete(main))
        throw Error(main.string() + ": " + files.what + " there is incomplete; finish it with --resume first");
      return true;
  }
  return false;
}

void RecordFolder::watch(std::function<std::string(const char*)> record_interruption, bool exit_on_interrupt) {
  record_interruption_ = std::move(record_interruption);
  exit_on_interrupt_ = exit_on_interrupt;
  watch_.emplace([this](int signal) { on_signal(signal); });
}

void RecordFolder::watch_record(const RecordFiles& files, std::function<std::string()> write_incomplete,
                                bool exit_on_interrupt) {
  const fs::path main = dir_ / files.main;
  watch(
      [main, command = files.command, write_incomplete = std::move(write_incomplete),
       exit_on_interrupt](const char* signal) {
        const std::string held = write_incomplete();
        return std::string(signal) + ": stopped; " + held + " are in " + main.string() + " (complete: false); " +
               resume_hint(command, exit_on_interrupt);
      },
      exit_on_interrupt);
}

void RecordFolder::on_signal(int signal) {
  {
    std::lock_guard lock(mutex_);
    if (!finished_) {
      std::string line;
      try {
        line = record_interruption_(signal_name(signal));
      } catch (const std::exception& e) {
        line = std::string(signal_name(signal)) + ": stopped; recording what completed failed: " + e.what();
      }
      remove_temporary_files(dir_);
      if (exit_on_interrupt_) std::fprintf(stderr, "vprbench: %s\n", line.c_str());
      interrupted_ = line;
      finished_ = true;  // nothing more is written
    }
  }
  std::fflush(stderr);
  std::fflush(stdout);
  if (exit_on_interrupt_) _exit(128 + signal);
}

void RecordFolder::write(const std::function<void()>& write) {
  std::lock_guard lock(mutex_);
  if (!interrupted_.empty()) throw RunInterrupted(interrupted_);
  write();
}

void RecordFolder::write_last(const std::function<void()>& write) {
  std::lock_guard lock(mutex_);
  if (!interrupted_.empty()) throw RunInterrupted(interrupted_);
  write();
  finished_ = true;
}

std::string resume_hint(const std::string& command, bool exit_on_interrupt) {
  return exit_on_interrupt ? "`vprbench " + command + " --resume` with the same options finishes it"
                           : "the same call with resume=True finishes it";
}

}  // namespace vprbench::pipeline
