#include <cstdio>
#include <filesystem>

#include "vprbench/cli/commands.h"
#include "vprbench/core/error.h"
#include "vprbench/pipeline/slurm_script.h"

namespace vprbench::cli {

namespace {

// The running binary, so that the jobs run the same vprbench that wrote the script.
std::filesystem::path slurm_own_binary() {
  std::error_code ec;
  auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path("vprbench") : self;
}

}  // namespace

void add_slurm_script_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand("slurm-script",
                                 "Print an sbatch array job: encode a dataset's shards into a cache, then eval as a "
                                 "dependent job (docs/cache.md)");
  struct Args {
    SlurmScriptOptions options;
    std::string vprbench, dataset, cache, out, log_dir;
  };
  auto args = std::make_shared<Args>();
  auto& o = args->options;
  sub->add_option("--dataset", args->dataset, "dataset folder (as the jobs will see it)")->required();
  sub->add_option("--technique", o.techniques, "technique spec (repeatable)")->required();
  sub->add_option("--cache", args->cache, "descriptor cache folder, shared by the nodes")->required();
  sub->add_option("--out", args->out, "the eval's output folder")->required();
  sub->add_option("--shards", o.shards, "shards per technique (array tasks = techniques x shards)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--job-name", o.job_name, "job name prefix")->capture_default_str();
  sub->add_option("--partition", o.partition, "Slurm partition (default: the cluster's)");
  sub->add_option("--time", o.time_limit, "Slurm --time of each job, e.g. 01:00:00");
  sub->add_option("--mem", o.memory, "Slurm --mem of each job, e.g. 8G");
  sub->add_option("--cpus-per-task", o.cpus_per_task, "cores per job (also each encode's --threads)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--log-dir", args->log_dir, "folder of the jobs' logs (default: CACHE/logs; created now)");
  sub->add_option("--vprbench", args->vprbench, "the vprbench binary the jobs run (default: this one)");
  sub->add_option("--eval-arg", o.eval_args, "one more word for the eval, e.g. --eval-arg=--protocol (repeatable)");
  sub->add_option("--dataset-arg", o.dataset_args,
                  "one more word for both encode and eval, e.g. --dataset-arg=--format (repeatable)");
  actions.emplace_back(sub, [args] {
    auto options = args->options;
    auto absolute = [](const std::string& p) { return std::filesystem::absolute(p).lexically_normal(); };
    options.vprbench = args->vprbench.empty() ? slurm_own_binary() : absolute(args->vprbench);
    options.dataset = absolute(args->dataset);
    options.cache_dir = absolute(args->cache);
    options.out = absolute(args->out);
    options.log_dir = args->log_dir.empty() ? options.cache_dir / "logs" : absolute(args->log_dir);
    const std::string script = slurm_array_script(options);
    // Slurm does not create the folder of --output: a job whose log cannot be opened fails without a word.
    std::error_code ec;
    std::filesystem::create_directories(options.log_dir, ec);
    if (ec) throw Error(options.log_dir.string() + ": cannot create the log folder (" + ec.message() + ")");
    std::fputs(script.c_str(), stdout);
    return 0;
  });
}

}  // namespace vprbench::cli
