#include <cstdint>
#include <cstdio>

#include "vprbench/cli/commands.h"
#include "vprbench/cli/run_flags.h"
#include "vprbench/pipeline/invariance.h"

namespace vprbench::cli {

void add_invariance_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "invariance",
      "Invariance analysis: a keyframe against varied images of its place and of another, per axis of variation");
  struct Args {
    std::vector<std::string> datasets, techniques;
    std::string layout;
  };
  auto args = std::make_shared<Args>();
  auto run = std::make_shared<RunFlags>();
  sub->add_option("--dataset", args->datasets,
                  "variation-set folder: pointfeatures, qut-multilane, mit-multiillum naming or a layout.json "
                  "(repeatable)")
      ->required();
  sub->add_option("--layout", args->layout,
                  "read every --dataset with this layout instead of detecting it (see docs/invariance.md)");
  sub->add_option("--technique", args->techniques, "image technique spec, e.g. hog, cohog:et=0.4 (repeatable)")
      ->required();
  add_run_flags(sub, run,
                kProtocolFlag | kThreadsFlag | kImageFlags | kCacheFlag | kResumeFlag | kForceFlag | kNoReportFlag,
                "invariance analysis", "invariance.json, invariance.csv; it may hold an eval's results");
  actions.emplace_back(sub, [args, run] {
    InvarianceCommandOptions options;
    run->apply(options);
    for (const auto& d : args->datasets) options.datasets.emplace_back(d);
    options.layout = args->layout;
    options.techniques = args->techniques;
    options.command_line = invoked_command_line();
    options.show_progress = true;  // a terminal gets one line updated in place, a log a plain line now and then
    const InvarianceSummary summary = run_invariance(options);
    std::printf("\n%zu runs; results in %s and %s\n", summary.runs, summary.invariance_json.c_str(),
                summary.invariance_csv.c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
