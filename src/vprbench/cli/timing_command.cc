#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "vprbench/cli/commands.h"
#include "vprbench/cli/run_flags.h"
#include "vprbench/pipeline/timing.h"

namespace vprbench::cli {

namespace {

// A map size: a whole number >= 1, written plainly or as 1e6.
std::optional<std::size_t> timing_parse_map_size(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < 1 || v > 1e8 || v != std::floor(v)) return std::nullopt;
  return static_cast<std::size_t>(v);
}

}  // namespace

void add_timing_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "timing", "Retrieval time against map size, measured: t_R(Z) of one query against Z refs, beside t_e + Z t_m");
  struct Args {
    std::vector<std::string> techniques, map_sizes{"100", "1000", "10000", "100000", "1000000"};
    std::string dataset, dtype;
    std::size_t dims = 0, block_mb = 1024, max_queries = 20, max_refs = 1000;
    int repeats = 5;
    double budget_s = 30;
  };
  auto args = std::make_shared<Args>();
  auto run = std::make_shared<RunFlags>();
  sub->add_option("--technique", args->techniques,
                  "technique spec (repeatable): an image technique (hog, cnn:model=...), or a precomputed one timed "
                  "as a plain dot product of --dims/--dtype");
  sub->add_option("--dataset", args->dataset, "dataset folder whose query/ and ref/ images give real descriptors");
  sub->add_option("--map-sizes", args->map_sizes, "map sizes Z, increasing (comma-separated; 1e6 is accepted)")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            return timing_parse_map_size(value) ? std::string()
                                                : "'" + value + "' is not a whole number between 1 and 1e8";
          },
          "Z"));
  auto* dims = sub->add_option("--dims", args->dims, "time a plain dot-product technique of this many values")
                   ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 24));
  auto* dtype =
      sub->add_option("--dtype", args->dtype, "its values' type")->check(CLI::IsMember({"float32", "float64"}));
  dims->needs(dtype);
  dtype->needs(dims);
  sub->add_option("--repeats", args->repeats, "timed retrievals per map size")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  sub->add_option("--budget-s", args->budget_s,
                  "stop repeating a map size after this many seconds (3 repeats at least)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--block-mb", args->block_mb, "the streamed block of distinct descriptors, at most this many MiB")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{8192}));
  sub->add_option("--max-queries", args->max_queries, "query images encoded (t_e, t_m, the timed queries)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--max-refs", args->max_refs, "reference images encoded as real descriptors")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  add_run_flags(sub, run, kProtocolFlag | kImageFlags | kResumeFlag | kForceFlag | kNoReportFlag, "timing measurement",
                "timing.json, timing.csv; it may hold an eval's results");
  actions.emplace_back(sub, [args, run, dims] {
    TimingCommandOptions options;
    run->apply(options);
    options.techniques = args->techniques;
    options.dataset = args->dataset;
    options.map_sizes.clear();
    for (const auto& z : args->map_sizes) options.map_sizes.push_back(*timing_parse_map_size(z));
    if (dims->count()) {
      options.dims = args->dims;
      options.dtype = args->dtype;
    }
    options.repeats = args->repeats;
    options.budget_s_per_size = args->budget_s;
    options.block_mb = args->block_mb;
    options.max_queries = args->max_queries;
    options.max_refs = args->max_refs;
    options.command_line = invoked_command_line();
    options.show_progress = true;
    const TimingSummary summary = run_timing(options);
    std::printf("\n%zu techniques timed; results in %s and %s\n", summary.runs, summary.timing_json.c_str(),
                summary.timing_csv.c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
