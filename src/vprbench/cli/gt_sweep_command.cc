#include <cstdint>
#include <cstdio>

#include "vprbench/analysis/gt_sweep.h"
#include "vprbench/cli/commands.h"
#include "vprbench/cli/dataset_flags.h"
#include "vprbench/cli/run_flags.h"
#include "vprbench/core/error.h"
#include "vprbench/pipeline/gt_sweep.h"
#include "vprbench/results/metric_table.h"

namespace vprbench::cli {

void add_gt_sweep_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "gt-sweep",
      "Ground-truth sweep: each technique's scores against ground truths of tolerance 0..k frames, and how stable "
      "the ranking of the techniques stays (docs/gt-sweep.md)");
  struct Args {
    std::string dataset, tolerance = "0..5", centre = "diagonal",
                         rank_by = results::metric_column(results::MetricId::kAucPr).key;
    std::vector<int> tolerances = analysis::parse_tolerances("0..5");  // read once, by --tolerance's check
    std::vector<std::string> techniques;
    bool swap = false;
  };
  auto args = std::make_shared<Args>();
  auto run = std::make_shared<RunFlags>();
  auto* dataset_option = sub->add_option("--dataset", args->dataset, "dataset folder (one)");
  sub->add_option("--technique", args->techniques,
                  "technique spec, e.g. precomputed:DIR, hog (repeatable; each is evaluated once)")
      ->required();
  // A bad list or centre is a usage error (exit 2), told in analysis/gt_sweep.h's words.
  const CLI::Validator tolerance_list(
      [args](std::string& text) {
        try {
          args->tolerances = analysis::parse_tolerances(text);
        } catch (const Error& e) {
          // CLI11 puts the option's name in front of the message: say it once.
          std::string message = e.what();
          if (message.rfind("--tolerance ", 0) == 0) message.erase(0, 12);
          return message;
        }
        return std::string();
      },
      "A..B|k,k,...");
  sub->add_option("--tolerance", args->tolerance, "tolerances k in frames: a range A..B and/or a comma list")
      ->capture_default_str()
      ->check(tolerance_list);
  sub->add_option("--centre", args->centre,
                  "diagonal (GT of query q = refs q-k..q+k; needs as many queries as refs) or given (the dataset's "
                  "ground truth widened by k)")
      ->capture_default_str()
      ->check(CLI::IsMember({"diagonal", "given"}));
  sub->add_option("--rank-by", args->rank_by,
                  "the metric the techniques are ranked by at each ground truth (rank stability, the top technique, "
                  "the figure): any key of the metric table, e.g. auc_pr, recall_at_1, extended_precision")
      ->capture_default_str();
  sub->add_flag("--swap", args->swap,
                "also sweep with queries and references swapped (scores transposed, ground truth inverted)");
  add_run_flags(sub, run, kProtocolFlag | kThreadsFlag | kImageFlags | kResumeFlag | kForceFlag | kNoReportFlag,
                "ground-truth sweep", "gt_sweep.json, gt_sweep.csv; it may hold an eval's results");
  auto dataset_flags = std::make_shared<DatasetFlags>();
  add_dataset_flags(sub, dataset_flags, dataset_option);
  actions.emplace_back(sub, [args, run, dataset_flags] {
    GtSweepCommandOptions options;
    run->apply(options);
    options.dataset_options = dataset_flags->options();
    options.dataset =
        dataset_flags->loose() ? dataset_flags->loose_dataset_path() : std::filesystem::path(args->dataset);
    options.techniques = args->techniques;
    options.tolerances = args->tolerances;
    options.centre = analysis::parse_gt_centre(args->centre);
    options.swap = args->swap;
    options.rank_by = results::metric_ref_of_key(args->rank_by, "--rank-by");
    options.command_line = invoked_command_line();
    options.show_progress = true;
    const GtSweepSummary summary = run_gt_sweep(options);
    std::printf("\nresults in %s and %s\n", summary.gt_sweep_json.c_str(), summary.gt_sweep_csv.c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
