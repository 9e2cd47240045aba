#pragma once
// What every command that writes records shares (eval, sweep, gt-sweep, invariance, timing, and the stages run on
// them): parsed once by cli/run_flags.h, with one help text each, and checked once here. Each command's options
// derive from it.
#include <filesystem>
#include <string>

#include "vprbench/core/protocol.h"
#include "vprbench/io/image_io.h"

namespace vprbench {

// How a command opens its records in the output folder (pipeline/record_folder.h): a new record (none of the
// command's files may be there, unless `force` replaces them), --resume (finish an interrupted record: only the
// missing units of work are done) or --append (add units to a complete record).
enum class OutputMode { kNew, kResume, kAppend };

// --resume and --append: the one mapping every command and the Python module use. Throws vprbench::Error when both
// are given.
OutputMode output_mode_of(bool resume, bool append);

struct RunOptions {
  Protocol protocol = Protocol::kStandard;  // --protocol: the metric definitions (core/protocol.h)
  int threads = 0;                          // --threads: 0 = all cores
  ImageReadOptions images;                  // --max-image-pixels, --allow-damaged-images
  // --cache DIR: descriptors reused from and written to this cache (technique/descriptor_cache.h); empty = none.
  std::filesystem::path cache_dir;
  std::filesystem::path out;           // --out
  OutputMode mode = OutputMode::kNew;  // --resume, --append
  bool force = false;                  // --force: replace the command's earlier record in `out`
  bool write_report = true;            // the report (report.html and its figures) after the records
  bool show_progress = false;          // progress on stderr
  std::string command_line;            // recorded as "command"
  // SIGINT/SIGTERM: what completed is recorded ("complete": false) and then the process exits with 128 + signal
  // (the CLI), or, when false (the Python module), the command throws pipeline::RunInterrupted once the unit of
  // work in progress returns (long work may stop early on pipeline::interrupt_pending()).
  bool exit_on_interrupt = true;

  // Throws vprbench::Error "<command>: --threads must be 0 (all cores) or a positive count, got -3" for the first
  // bad field.
  void check(const std::string& command) const;
};

}  // namespace vprbench
