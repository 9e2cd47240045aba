#include <cstdint>
#include <cstdio>

#include "vprbench/analysis/gt_sweep.h"
#include "vprbench/cli/commands.h"
#include "vprbench/cli/dataset_flags.h"
#include "vprbench/cli/image_flags.h"
#include "vprbench/core/error.h"
#include "vprbench/pipeline/gt_sweep.h"

namespace vprbench::cli {

void add_gt_sweep_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "gt-sweep",
      "Ground-truth sweep: each technique's scores against ground truths of tolerance 0..k frames, and how stable "
      "the ranking of the techniques stays (docs/gt-sweep.md)");
  struct Args {
    std::string dataset, tolerance = "0..5", centre = "diagonal", protocol = "standard", out;
    std::vector<std::string> techniques;
    int threads = 0;
    bool swap = false, force = false, no_report = false;
    ImageReadOptions images;  // --allow-damaged-images, --max-image-pixels
  };
  auto args = std::make_shared<Args>();
  auto* dataset_option = sub->add_option("--dataset", args->dataset, "dataset folder (one)");
  sub->add_option("--technique", args->techniques,
                  "technique spec, e.g. precomputed:DIR, hog (repeatable; each is evaluated once)")
      ->required();
  // A bad list or centre is a usage error (exit 2), told in analysis/gt_sweep.h's words.
  const CLI::Validator tolerance_list(
      [](std::string& text) {
        try {
          (void)analysis::parse_tolerances(text);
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
  sub->add_flag("--swap", args->swap,
                "also sweep with queries and references swapped (scores transposed, ground truth inverted)");
  sub->add_option("--protocol", args->protocol, "metric definitions: standard (corrected) or vprbench (the original's)")
      ->capture_default_str();
  sub->add_option("--threads", args->threads, "worker threads (0 = all cores)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--out", args->out, "output folder (may already hold an eval's results)")->required();
  sub->add_flag("--force", args->force, "replace an earlier gt_sweep.json and gt_sweep.csv in --out");
  sub->add_flag("--no-report", args->no_report, "do not write OUTDIR/report.html");
  add_image_read_flags(sub, args->images);
  auto dataset_flags = std::make_shared<DatasetFlags>();
  add_dataset_flags(sub, dataset_flags, dataset_option);
  actions.emplace_back(sub, [args, dataset_flags] {
    GtSweepCommandOptions options;
    options.dataset_options = dataset_flags->options();
    options.dataset =
        dataset_flags->loose() ? dataset_flags->loose_dataset_path() : std::filesystem::path(args->dataset);
    options.techniques = args->techniques;
    options.tolerance = args->tolerance;
    options.centre = args->centre;
    options.swap = args->swap;
    options.protocol = args->protocol;
    options.threads = args->threads;
    options.out = args->out;
    options.force = args->force;
    options.write_report = !args->no_report;
    options.command_line = invoked_command_line();
    options.show_progress = true;
    options.images = args->images;
    const GtSweepSummary summary = run_gt_sweep(options);
    std::printf("\nresults in %s and %s\n", summary.gt_sweep_json.c_str(), summary.gt_sweep_csv.c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
