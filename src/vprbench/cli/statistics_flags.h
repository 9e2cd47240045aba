#pragma once
// The statistics flags shared by `vprbench eval` and `vprbench compare`: --bootstrap, --seed, --block-length,
// --confidence (analysis/run_statistics.h).
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "vprbench/analysis/run_statistics.h"

namespace vprbench::cli {

struct StatisticsFlags {
  std::size_t replicates = 1000;
  std::uint64_t seed = 0;
  std::string block_length = "auto";
  double confidence = 0.95;

  // Throws vprbench::Error naming the flag when --block-length is neither "auto" nor a positive integer.
  analysis::StatisticsOptions options() const;
};

// Adds the flags to `sub`, writing into `flags` (which must outlive the parse).
void add_statistics_flags(CLI::App* sub, const std::shared_ptr<StatisticsFlags>& flags);

}  // namespace vprbench::cli
