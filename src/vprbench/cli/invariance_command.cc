#include <cstdint>
#include <cstdio>

#include "vprbench/cli/commands.h"
#include "vprbench/cli/image_flags.h"
#include "vprbench/pipeline/invariance.h"

namespace vprbench::cli {

void add_invariance_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "invariance",
      "Invariance analysis: a keyframe against varied images of its place and of another, per axis of variation");
  struct Args {
    std::vector<std::string> datasets, techniques;
    std::string layout, protocol = "standard", out, cache;
    int threads = 0;
    bool force = false, no_report = false;
    ImageReadOptions images;  // --allow-damaged-images, --max-image-pixels
  };
  auto args = std::make_shared<Args>();
  sub->add_option("--dataset", args->datasets,
                  "variation-set folder: pointfeatures, qut-multilane, mit-multiillum naming or a layout.json "
                  "(repeatable)")
      ->required();
  sub->add_option("--layout", args->layout,
                  "read every --dataset with this layout instead of detecting it (see docs/invariance.md)");
  sub->add_option("--technique", args->techniques, "image technique spec, e.g. hog, cohog:et=0.4 (repeatable)")
      ->required();
  sub->add_option("--protocol", args->protocol,
                  "standard (area between the curves) or vprbench (also the original's shoelace value)")
      ->capture_default_str();
  sub->add_option("--threads", args->threads, "worker threads (0 = all cores)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--out", args->out, "output folder (may already hold an eval's results)")->required();
  sub->add_option("--cache", args->cache, "descriptor cache folder: reuse and write descriptors (docs/cache.md)");
  sub->add_flag("--force", args->force, "replace an earlier invariance.json and invariance.csv in --out");
  sub->add_flag("--no-report", args->no_report, "do not write the report's invariance section");
  add_image_read_flags(sub, args->images);
  actions.emplace_back(sub, [args] {
    InvarianceCommandOptions options;
    for (const auto& d : args->datasets) options.datasets.emplace_back(d);
    options.layout = args->layout;
    options.techniques = args->techniques;
    options.protocol = args->protocol;
    options.threads = args->threads;
    options.out = args->out;
    options.force = args->force;
    options.write_report = !args->no_report;
    options.command_line = invoked_command_line();
    options.show_progress = true;  // a terminal gets one line updated in place, a log a plain line now and then
    options.images = args->images;
    options.cache_dir = args->cache;
    const InvarianceSummary summary = run_invariance(options);
    std::printf("\n%zu runs; results in %s and %s\n", summary.runs, summary.invariance_json.c_str(),
                summary.invariance_csv.c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
