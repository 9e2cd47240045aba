#include <cstdio>
#include <filesystem>
#include <memory>

#include "vprbench/cli/commands.h"
#include "vprbench/report/html_report.h"

namespace vprbench::cli {

void add_report_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "report",
      "Rebuild OUTDIR/report.html and OUTDIR/figures/ from OUTDIR/results.json and/or OUTDIR/invariance.json");
  struct Args {
    std::string outdir;
    ReportOptions options;
    bool no_exemplars = false;
  };
  auto args = std::make_shared<Args>();
  sub->add_option("outdir", args->outdir,
                  "Output folder of `vprbench eval` (results.json) and/or `vprbench invariance` (invariance.json)")
      ->required();
  sub->add_option("--frames-per-metre,-K", args->options.frames_per_metre,
                  "Platform-speed figure: frames the application needs per metre (K)")
      ->capture_default_str();
  sub->add_option("--map-sizes,-Z", args->options.map_sizes,
                  "Platform-speed figure: map sizes Z, one panel each (comma-separated)")
      ->delimiter(',')
      ->capture_default_str();
  sub->add_option("--max-speed", args->options.max_speed_mps, "Platform-speed figure: highest speed V shown (m/s)")
      ->capture_default_str();
  sub->add_option("--exemplar-queries", args->options.exemplar_queries,
                  "Exemplar matches: query indices to show (comma-separated; default: spread over the dataset)")
      ->delimiter(',');
  sub->add_option("--exemplars", args->options.exemplar_count, "Exemplar matches: how many queries to sample")
      ->capture_default_str();
  sub->add_flag("--no-exemplars", args->no_exemplars, "Skip the exemplar-matches image grid");
  actions.emplace_back(sub, [args] {
    args->options.exemplars = !args->no_exemplars;
    // Draws whichever of results.json and invariance.json the folder holds (results::read_invariance_json).
    const ReportOutput out = write_report_files(args->outdir, args->options);
    for (const auto& note : out.notes) std::fprintf(stderr, "vprbench: note: %s\n", note.c_str());
    std::printf("%s (%zu figure files in %s)\n", out.html.string().c_str(), out.figures.size(),
                (std::filesystem::path(args->outdir) / "figures").string().c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
