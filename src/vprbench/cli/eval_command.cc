#include <cstdint>
#include <cstdio>
#include <sstream>

#include "vprbench/cli/commands.h"
#include "vprbench/cli/dataset_flags.h"
#include "vprbench/cli/run_flags.h"
#include "vprbench/cli/statistics_flags.h"
#include "vprbench/core/error.h"
#include "vprbench/pipeline/evaluate.h"

namespace vprbench::cli {

namespace {

std::vector<int> parse_recall_list(const std::string& text) {
  std::vector<int> values;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    try {
      std::size_t used = 0;
      const int n = std::stoi(item, &used);
      if (used != item.size() || n < 1) throw std::invalid_argument(item);
      values.push_back(n);
    } catch (const std::exception&) {
      throw Error("--recall-at: expected positive integers separated by commas, got '" + text + "'");
    }
  }
  return values;
}

}  // namespace

void add_eval_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand("eval", "Evaluate techniques on datasets: every metric, results.json, CSVs, report");
  struct Args {
    std::vector<std::string> datasets, techniques;
    std::string recall_at, search = "exact";
    bool save_scores = false;
    long long top_k = 0;
  };
  auto args = std::make_shared<Args>();
  auto run = std::make_shared<RunFlags>();
  auto* dataset_option = sub->add_option("--dataset", args->datasets,
                                         "dataset folder in any layout `vprbench formats` lists (repeatable)");
  sub->add_option("--technique", args->techniques,
                  "technique spec, e.g. hog, cohog:et=0.4, precomputed:PATH (repeatable)")
      ->required();
  sub->add_option("--recall-at", args->recall_at, "RecallRate@N values, e.g. 1,5,10,20 (default: protocol's range)");
  sub->add_flag("--save-scores", args->save_scores, "also write scores/<dataset>/<technique>.npy (Q x R float32)");
  sub->add_option("--search", args->search,
                  "exact (every score, by our blocked kernels) or faiss:FACTORY[;nprobe=N][;efSearch=N], e.g. "
                  "'faiss:IVF1024,Flat;nprobe=16' (dense-descriptor techniques; docs/search.md)")
      ->capture_default_str();
  sub->add_option("--top-k", args->top_k,
                  "best refs per query saved in the per-query CSV (default: the largest RecallRate@N)");
  add_run_flags(
      sub, run, kProtocolFlag | kThreadsFlag | kImageFlags | kCacheFlag | kResumeFlag | kAppendFlag | kNoReportFlag,
      "evaluation", "results.json, per_query/, summaries, report; new or empty unless resumed or appended to");
  auto statistics = std::make_shared<StatisticsFlags>();
  add_statistics_flags(sub, statistics);
  auto dataset_flags = std::make_shared<DatasetFlags>();
  add_dataset_flags(sub, dataset_flags, dataset_option);
  actions.emplace_back(sub, [args, run, statistics, dataset_flags] {
    EvaluateOptions options;
    run->apply(options);
    options.dataset_options = dataset_flags->options();
    options.statistics = statistics->options();
    for (const auto& d : args->datasets) options.datasets.emplace_back(d);
    if (dataset_flags->loose()) options.datasets.push_back(dataset_flags->loose_dataset_path());
    options.techniques = args->techniques;
    if (!args->recall_at.empty()) options.metrics.recall_at = parse_recall_list(args->recall_at);
    options.save_scores = args->save_scores;
    options.search = parse_search_backend(args->search);
    if (args->top_k < 0) throw Error("--top-k: expected a positive number of refs, got " + std::to_string(args->top_k));
    options.top_k = static_cast<std::size_t>(args->top_k);
    options.command_line = invoked_command_line();
    // Always on: a terminal gets one line updated in place, a log gets a plain line every few seconds.
    options.show_progress = true;
    const EvaluateSummary summary = evaluate(options);
    std::printf("%zu runs; results in %s\n", summary.runs, summary.results_json.c_str());
    if (options.write_report) std::printf("report: %s\n", (options.out / "report.html").c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
