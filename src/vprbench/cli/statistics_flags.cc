#include "vprbench/cli/statistics_flags.h"

#include "vprbench/core/error.h"

namespace vprbench::cli {

analysis::StatisticsOptions StatisticsFlags::options() const {
  analysis::StatisticsOptions out;
  out.replicates = replicates;
  out.seed = seed;
  out.confidence = confidence;
  if (block_length != "auto") {
    std::size_t used = 0;
    unsigned long long value = 0;
    try {
      value = std::stoull(block_length, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != block_length.size() || value == 0 || block_length.front() == '-')
      throw Error("--block-length: expected auto or a positive number of queries, got '" + block_length + "'");
    out.block_length = static_cast<std::size_t>(value);
  }
  out.check();
  return out;
}

void add_statistics_flags(CLI::App* sub, const std::shared_ptr<StatisticsFlags>& flags) {
  sub->add_option("--bootstrap", flags->replicates,
                  "bootstrap replicates over queries for 95% intervals and paired tests (0 = no statistics)")
      ->capture_default_str();
  sub->add_option("--seed", flags->seed, "seed of the bootstrap (the same seed gives the same intervals)")
      ->capture_default_str();
  sub->add_option("--block-length", flags->block_length,
                  "moving-block length in queries, keeping neighbouring frames together (auto = ceil(Q^(1/3)); "
                  "1 = iid)")
      ->capture_default_str();
  sub->add_option("--confidence", flags->confidence, "confidence level of every interval")->capture_default_str();
}

}  // namespace vprbench::cli
