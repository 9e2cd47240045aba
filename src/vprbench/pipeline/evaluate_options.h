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
#include "vprbench/pipeline/run_options.h"
#include "vprbench/search/search_backend.h"
#include "vprbench/technique/technique.h"

namespace vprbench {

// What a command runs: its techniques on its datasets (pipeline/prepare.h builds and loads them all first).
struct PrepareOptions {
  std::vector<std::filesystem::path> datasets;
  DatasetLoadOptions dataset_options;   // how each is read: --format, --positive-radius, ... (cli/dataset_flags.h)
  std::vector<std::string> techniques;  // spec strings
  // Display names chosen by the caller, one per spec (`vprbench sweep`: "hog cell=8"); empty = each technique's
  // own name(). Repeats still get "-2", "-3" (prepare.h).
  std::vector<std::string> technique_names;
  // Builds the technique of one spec of `techniques`; empty = the registry's create_technique. The Python
  // module's vprbench.run hands its Python objects in this way, known for that run only.
  std::function<std::unique_ptr<Technique>(const std::string& spec)> technique_factory;
};

// What `vprbench eval` asks for: every technique on every dataset, every metric, written to an output
// folder (results.json, summary.csv, per_query/, optional scores/, and the HTML report).
struct EvaluateOptions : RunOptions, PrepareOptions {
  // The metrics' options; their protocol is RunOptions::protocol (evaluate() sets it from there).
  MetricsOptions metrics;
  bool save_scores = false;
  SearchBackend search;   // --search: exact (default) or a Faiss index (docs/search.md)
  std::size_t top_k = 0;  // refs per query kept in the per-query CSV; 0 = the largest RecallRate@N
  // Bootstrap intervals and paired tests after the last run (--bootstrap, --seed, --block-length, --confidence);
  // replicates 0 turns them off. Its `threads` follows `threads`.
  analysis::StatisticsOptions statistics;

  // Throws vprbench::Error naming the first bad option.
  void check() const;
};

}  // namespace vprbench
