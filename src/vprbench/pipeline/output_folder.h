#pragma once
// The output folder of one `vprbench eval`: held under an exclusive lock for the whole run (a second run on
// the same --out fails at once, naming the holder), and opened the way the user asked: a new folder (which
// must be empty), --resume (finish an interrupted run) or --append (add runs to a complete one); `vprbench
// invariance` opens it beside what it holds (kBeside), under the same lock.
#include <filesystem>
#include <optional>
#include <string>

#include "vprbench/pipeline/evaluate_options.h"
#include "vprbench/results/run_record.h"

namespace vprbench::pipeline {

class OutputFolder {
 public:
  // Creates the folder when missing, takes the lock (OUTDIR/.vprbench.lock, holding our PID and command),
  // checks the folder against `mode`, loads results.json for resume and append, and removes temporary files
  // that an interrupted run left. Throws vprbench::Error naming the folder and what to do.
  OutputFolder(const std::filesystem::path& dir, OutputMode mode, const std::string& command);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  // The earlier run's results (resume and append only).
  const std::optional<results::ResultsDocument>& earlier() const { return earlier_; }

  static const char* lock_file_name() { return ".vprbench.lock"; }

 private:
  std::filesystem::path dir_;
  int lock_fd_ = -1;
  std::optional<results::ResultsDocument> earlier_;
};

}  // namespace vprbench::pipeline
