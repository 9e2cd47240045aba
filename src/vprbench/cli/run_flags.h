#pragma once
// The flags of pipeline/run_options.h (RunOptions), registered with one help text each for every command that
// writes records (eval, sweep, gt-sweep, invariance, timing) and read into RunOptions in one place.
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "vprbench/pipeline/run_options.h"

namespace vprbench::cli {

// Which of the run flags a command takes.
enum RunFlag : unsigned {
  kProtocolFlag = 1u << 0,  // --protocol
  kThreadsFlag = 1u << 1,   // --threads
  kImageFlags = 1u << 2,    // --allow-damaged-images, --max-image-pixels
  kCacheFlag = 1u << 3,     // --cache
  kResumeFlag = 1u << 4,    // --resume
  kAppendFlag = 1u << 5,    // --append
  kForceFlag = 1u << 6,     // --force
  kNoReportFlag = 1u << 7,  // --no-report
};

struct RunFlags {
  std::string protocol = "standard", out, cache;
  int threads = 0;
  bool resume = false, append = false, force = false, no_report = false;
  ImageReadOptions images;

  // Everything the flags say, into `options` (protocol parsed, the output mode mapped once); the command line,
  // progress and interruption are the command's.
  void apply(RunOptions& options) const;
};

// Adds `which` flags and the required --out to `sub`, bound to `flags` (which must outlive the parse). `record`
// names what the command writes ("ground-truth sweep") and `files` its files ("gt_sweep.json, gt_sweep.csv").
void add_run_flags(CLI::App* sub, const std::shared_ptr<RunFlags>& flags, unsigned which, const std::string& record,
                   const std::string& files);

// --threads and --protocol for the commands that take them without the rest of the run flags (demo, encode,
// make-dataset, train-vocabulary): the same help text and check as add_run_flags'.
CLI::Option* add_threads_flag(CLI::App* sub, int& threads);
CLI::Option* add_protocol_flag(CLI::App* sub, std::string& protocol);

}  // namespace vprbench::cli
