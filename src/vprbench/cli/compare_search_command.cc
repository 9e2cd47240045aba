#include <cstdio>
#include <memory>

#include "vprbench/cli/commands.h"
#include "vprbench/pipeline/compare_search.h"

namespace vprbench::cli {

void add_compare_search_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "compare-search", "One technique searched by several --search backends (one eval each) against the exact one");
  struct Args {
    std::vector<std::string> outdirs;
    std::string dataset, technique, csv;
    std::vector<int> recall_at{1, 5, 10, 20};
  };
  auto args = std::make_shared<Args>();
  sub->add_option("outdirs", args->outdirs, "output folders of `vprbench eval`, one of them searched exactly")
      ->required();
  sub->add_option("--dataset", args->dataset, "dataset name (needed when a folder holds several)");
  sub->add_option("--technique", args->technique, "technique name (needed when a folder holds several)");
  sub->add_option("--csv", args->csv, "also write the table as CSV to this file");
  sub->add_option("--recall-at", args->recall_at, "the N of Recall@N to compare, those every run reports")
      ->delimiter(',')
      ->capture_default_str();
  actions.emplace_back(sub, [args] {
    pipeline::CompareSearchRequest request;
    for (const auto& dir : args->outdirs) request.outdirs.emplace_back(dir);
    request.dataset = args->dataset;
    request.technique = args->technique;
    request.recall_at = args->recall_at;
    const analysis::SearchComparison comparison = pipeline::compare_search(request);
    std::fputs(pipeline::compare_search_text(comparison).c_str(), stdout);
    if (!args->csv.empty()) pipeline::write_compare_search_csv(args->csv, comparison);
    return 0;
  });
}

}  // namespace vprbench::cli
