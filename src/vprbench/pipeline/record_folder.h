#pragma once
// The output folder of a command that writes records (eval, sweep, gt-sweep, invariance, timing): held under an
// exclusive lock for the whole run (a second run on the same --out fails at once, naming the holder), its record
// claimed in the mode asked for (new, --resume, --append, --force), written after each unit of work under one
// mutex, and watched for SIGINT/SIGTERM, on which what completed is recorded before the process exits. Every
// command resumes the same way: it reads its record back, skips the units already there, and writes what an
// uninterrupted run writes.
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/pipeline/interrupt_watch.h"
#include "vprbench/pipeline/run_options.h"

namespace vprbench::pipeline {

// The files a command keeps in the folder.
struct RecordFiles {
  std::string command;                        // "gt-sweep", for messages
  std::string what;                           // "a ground-truth sweep", for messages
  std::filesystem::path main;                 // the record read back by --resume and --append: gt_sweep.json
  std::vector<std::filesystem::path> beside;  // written with it: gt_sweep.csv
  // eval: a new record needs the folder empty (it writes per_query/, scores/, figures/ besides).
  bool whole_folder = false;
  bool appendable = false;  // --append adds units to a complete record (eval, sweep); otherwise it is refused
  // Whether the main file says "complete": true (it throws vprbench::Error naming the file when unreadable); set by
  // claim_record from the record's reader.
  std::function<bool(const std::filesystem::path&)> is_complete;
};

class RecordFolder {
 public:
  // Creates the folder when missing, takes the lock (DIR/.vprbench.lock, holding our PID and command) and removes
  // temporary files that an interrupted run left. Throws vprbench::Error naming the folder and what to do.
  RecordFolder(const std::filesystem::path& dir, const std::string& command);
  ~RecordFolder();
  RecordFolder(const RecordFolder&) = delete;
  RecordFolder& operator=(const RecordFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }

  // Claims `files` in `mode`. kNew: none of them may be there (`force` removes them first; with whole_folder the
  // folder must be empty); kResume: the main file must be there and incomplete; kAppend: there and complete.
  // Throws vprbench::Error naming the file and what to do. Returns true when an earlier record is to be
  // continued (kResume, kAppend).
  bool claim(const RecordFiles& files, OutputMode mode, bool force);
  // claim() for a record that is one document with a "complete" field, read by `read`: returns the earlier document
  // when one is continued (--resume, --append), read once, and nothing for a new record.
  template <class Document>
  std::optional<Document> claim_record(RecordFiles files, OutputMode mode, bool force,
                                       Document (*read)(const std::filesystem::path&)) {
    std::optional<Document> earlier;
    files.is_complete = [&earlier, read](const std::filesystem::path& file) {
      earlier = read(file);
      return earlier->complete;
    };
    if (!claim(files, mode, force)) return std::nullopt;
    return earlier;
  }

  // From now on a SIGINT/SIGTERM runs `record_interruption(signal name)` under the write lock (it writes the record
  // as it stands and returns the line to say), then the process exits with 128 + signal (exit_on_interrupt), or
  // the next write() throws RunInterrupted with that line.
  void watch(std::function<std::string(const char* signal)> record_interruption, bool exit_on_interrupt);
  // watch() for a record that is one document with a "complete" flag: `write_incomplete()` writes it as it stands
  // with "complete": false and says what it holds ("the 2 finished runs"), and the line names the file and how to
  // resume.
  void watch_record(const RecordFiles& files, std::function<std::string()> write_incomplete, bool exit_on_interrupt);
  // Runs `write` under the lock that every write of the folder holds, so a signal never lands mid-write; throws
  // RunInterrupted first when an interruption was recorded.
  void write(const std::function<void()>& write);
  // write(), after which the record is complete: a signal from now on records nothing.
  void write_last(const std::function<void()>& write);

  static const char* lock_file_name() { return ".vprbench.lock"; }

 private:
  void on_signal(int signal);

  std::filesystem::path dir_;
  int lock_fd_ = -1;
  std::mutex mutex_;
  std::function<std::string(const char*)> record_interruption_;
  bool exit_on_interrupt_ = true;
  bool finished_ = false;
  std::string interrupted_;  // the line recorded on a signal
  std::optional<InterruptWatch> watch_;
};

// "resume with `vprbench CMD --resume` and the same options": the hint an interruption line ends with.
std::string resume_hint(const std::string& command, bool exit_on_interrupt);

}  // namespace vprbench::pipeline
