#pragma once
// `vprbench timing`: retrieval time against map size, measured (analysis/retrieval_timing.h), for every
// technique (and every DNN backend a cnn technique can run on), recorded in OUTDIR/timing.json and timing.csv
// after every technique ("complete": false until the last), a table on stdout, then the report. docs/timing.md.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/pipeline/run_options.h"

namespace vprbench {

struct TimingCommandOptions : RunOptions {
  std::vector<std::string> techniques;  // specs: image techniques, or precomputed ones timed by --dims/--dtype
  std::filesystem::path dataset;        // query/ and ref/ images for the real descriptors; empty = none
  std::vector<std::size_t> map_sizes{100, 1000, 10000, 100000, 1000000};
  std::optional<std::size_t> dims;  // with dtype: a plain dot-product technique of that shape
  std::string dtype;
  int repeats = 5;
  double budget_s_per_size = 30;
  std::size_t block_mb = 1024;   // the streamed block's bound (MiB)
  std::size_t max_queries = 20;  // query images encoded for t_e and t_m
  std::size_t max_refs = 1000;   // reference images encoded as real descriptors

  // Throws vprbench::Error naming the first bad option.
  void check() const;
};

struct TimingSummary {
  std::filesystem::path timing_json, timing_csv;
  std::size_t runs = 0;
};

// Throws vprbench::Error on bad input before writing anything (techniques are built and the dataset loaded
// first).
TimingSummary run_timing(const TimingCommandOptions& options);

}  // namespace vprbench
