#pragma once
// `vprbench slurm-script`: an sbatch array job that encodes a dataset's shards into a descriptor cache, one task
// per (technique, shard), whose first task submits the evaluation as a job depending on the whole array
// (--dependency=afterok:<array job>). docs/cache.md shows it.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace vprbench {

struct SlurmScriptOptions {
  std::filesystem::path vprbench;  // the binary the jobs run (absolute)
  std::filesystem::path dataset;
  std::vector<std::string> techniques;
  std::filesystem::path cache_dir;
  std::filesystem::path out;  // the eval's output folder
  std::size_t shards = 4;
  std::string job_name = "vprbench";
  std::string partition;                  // "" = the cluster's default
  std::string time_limit;                 // --time, "" = the partition's default
  std::string memory;                     // --mem, "" = default
  int cpus_per_task = 2;                  // also each task's --threads
  std::filesystem::path log_dir;          // "" = the cache folder's logs/
  std::vector<std::string> eval_args;     // extra eval arguments, each one word (e.g. --protocol, vprbench)
  std::vector<std::string> dataset_args;  // dataset flags given to both encode and eval (--format, ...)
};

// The script's text. Throws vprbench::Error naming the option when one is empty or not usable.
std::string slurm_array_script(const SlurmScriptOptions& options);

// `word` quoted for bash (single quotes).
std::string shell_quote(const std::string& word);

}  // namespace vprbench
