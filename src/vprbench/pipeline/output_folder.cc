#include "vprbench/pipeline/output_folder.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/results/results_json.h"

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
    if (entry.path().filename() != OutputFolder::lock_file_name()) return true;
  return false;
}

}  // namespace

OutputFolder::OutputFolder(const fs::path& dir, OutputMode mode, const std::string& command) : dir_(dir) {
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

  const fs::path results_file = dir / "results.json";
  switch (mode) {
    case OutputMode::kNew:
      if (has_entries_besides_lock(dir))
        throw Error(dir.string() +
                    ": output folder is not empty; use --resume to finish an interrupted run there, --append to add "
                    "techniques or datasets to its results, or choose another --out");
      break;
    case OutputMode::kResume:
      if (!fs::exists(results_file)) throw Error(results_file.string() + ": nothing to resume (no results.json)");
      earlier_ = results::read_results_json(results_file);
      if (earlier_->complete)
        throw Error(results_file.string() + ": the run there is complete; use --append to add techniques or datasets");
      break;
    case OutputMode::kAppend:
      if (!fs::exists(results_file)) throw Error(results_file.string() + ": nothing to append to (no results.json)");
      earlier_ = results::read_results_json(results_file);
      if (!earlier_->complete)
        throw Error(results_file.string() + ": the run there is incomplete; finish it with --resume first");
      break;
    case OutputMode::kBeside:  // the command checks its own files
      break;
  }
  // Nobody else writes here while we hold the lock: temporary files are leftovers of an interrupted run.
  remove_temporary_files(dir);
}

OutputFolder::~OutputFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock; the file stays, naming the last holder
}

}  // namespace vprbench::pipeline
