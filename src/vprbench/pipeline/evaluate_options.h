#pragma once
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vprbench/analysis/run_statistics.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/io/image_io.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/search/search_backend.h"
#include "vprbench/technique/technique.h"

namespace vprbench {

// How the output folder is opened: a new run (the folder must be empty), --resume (finish an interrupted run:
// only the missing dataset x technique pairs are evaluated) or --append (add pairs to complete results); or,
// for `vprbench invariance`, beside whatever the folder holds (an eval's results), nothing loaded.
enum class OutputMode { kNew, kResume, kAppend, kBeside };

// What `vprbench eval` asks for: every technique on every dataset, every metric, written to an output
// folder (results.json, summary.csv, per_query/, optional scores/, and the HTML report).
struct EvaluateOptions {
  std::vector<std::filesystem::path> datasets;
  DatasetLoadOptions dataset_options;   // how each is read: --format, --positive-radius, ... (cli/dataset_flags.h)
  std::vector<std::string> techniques;  // spec strings
  // Display names chosen by the caller, one per spec (`vprbench sweep`: "hog cell=8"); empty = each technique's
  // own name(). Repeats still get "-2", "-3" (prepare.h).
  std::vector<std::string> technique_names;
  // Builds the technique of one spec of `techniques`; empty = the registry's create_technique. The Python
  // module's vprbench.run hands its Python objects in this way, known for that run only.
  std::function<std::unique_ptr<Technique>(const std::string& spec)> technique_factory;
  MetricsOptions metrics;
  bool save_scores = false;
  SearchBackend search;                // --search: exact (default) or a Faiss index (docs/search.md)
  std::size_t top_k = 0;               // refs per query kept in the per-query CSV; 0 = the largest RecallRate@N
  OutputMode mode = OutputMode::kNew;  // --resume, --append
  bool write_report = true;            // OUTDIR/report.html and OUTDIR/figures/ (report/html_report.h)
  std::filesystem::path out;
  int threads = 0;  // 0 = all cores
  bool show_progress = false;
  // Pixel cap and damaged images (--max-image-pixels, --allow-damaged-images), handed to the techniques.
  ImageReadOptions images;
  // --cache DIR: descriptors reused from and written to this cache (technique/descriptor_cache.h); empty = none.
  std::filesystem::path cache_dir;
  std::string command_line;  // recorded in results.json as "command"
  // SIGINT/SIGTERM: the finished runs are recorded ("complete": false, "interrupted") and then the process exits
  // with 128 + signal (the CLI), or, when false (the Python module), evaluate() throws pipeline::RunInterrupted
  // once the technique in progress returns (a technique may stop early on pipeline::interrupt_pending()).
  bool exit_on_interrupt = true;
  // Bootstrap intervals and paired tests after the last run (--bootstrap, --seed, --block-length, --confidence);
  // replicates 0 turns them off. Its `threads` follows `threads`.
  analysis::StatisticsOptions statistics;

  // Throws vprbench::Error naming the first bad option.
  void check() const;
};

}  // namespace vprbench
