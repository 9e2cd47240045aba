#include <cstdio>
#include <memory>

#include "vprbench/cli/commands.h"
#include "vprbench/cli/statistics_flags.h"
#include "vprbench/pipeline/compare.h"

namespace vprbench::cli {

void add_compare_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "compare", "Two techniques of an evaluation on the same queries: intervals, paired bootstrap, McNemar");
  struct Args {
    std::string outdir, a, b, dataset;
  };
  auto args = std::make_shared<Args>();
  sub->add_option("outdir", args->outdir, "output folder of `vprbench eval` (results.json, per_query/)")->required();
  sub->add_option("--a", args->a, "technique name as in results.json")->required();
  sub->add_option("--b", args->b, "technique name as in results.json")->required();
  sub->add_option("--dataset", args->dataset, "dataset name (needed when both ran on several)");
  auto statistics = std::make_shared<StatisticsFlags>();
  add_statistics_flags(sub, statistics);
  actions.emplace_back(sub, [args, statistics] {
    pipeline::CompareRequest request{args->outdir, args->a, args->b, args->dataset, statistics->options()};
    const pipeline::CompareResult result = pipeline::compare_techniques(request);
    std::fputs(pipeline::compare_text(result, args->a, args->b).c_str(), stdout);
    return 0;
  });
}

}  // namespace vprbench::cli
