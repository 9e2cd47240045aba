#include <cstdint>
#include <cstdio>

#include "vprbench/cli/commands.h"
#include "vprbench/cli/image_flags.h"
#include "vprbench/pipeline/sweep.h"
#include "vprbench/pipeline/sweep_console.h"

namespace vprbench::cli {

void add_sweep_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "sweep", "Run one technique once per value of a spec parameter (e.g. hog cell=8,16,32): accuracy, size, time");
  struct Args {
    std::string dataset, technique, protocol = "standard", out;
    std::vector<std::string> params;
    bool save_scores = false, no_report = false, resume = false, append = false;
    int threads = 0;
    ImageReadOptions images;  // --allow-damaged-images, --max-image-pixels
  };
  auto args = std::make_shared<Args>();
  sub->add_option("--dataset", args->dataset, "dataset folder in the VPR-Bench template")->required();
  sub->add_option("--technique", args->technique,
                  "base technique spec; its other parameters as usual, e.g. hog or cohog:et=0.5")
      ->required();
  sub->add_option("--param", args->params,
                  "NAME=V1,V2,...: the parameter to sweep (see `vprbench techniques`); repeat it to step further "
                  "parameters in lockstep, e.g. --param cell=8,16 --param block=16,32")
      ->required();
  sub->add_option("--protocol", args->protocol, "metric definitions: standard (corrected) or vprbench (the original's)")
      ->capture_default_str();
  sub->add_flag("--save-scores", args->save_scores, "also write scores/<dataset>/<run>.npy (Q x R float32)");
  sub->add_flag("--no-report", args->no_report, "do not write report.html");
  sub->add_option("--threads", args->threads, "worker threads (0 = all cores)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  auto* resume =
      sub->add_flag("--resume", args->resume, "finish an interrupted sweep in --out: run only the values not done yet");
  auto* append = sub->add_flag("--append", args->append, "add values to the complete sweep in --out");
  resume->excludes(append);
  sub->add_option("--out", args->out, "output folder")->required();
  add_image_read_flags(sub, args->images);
  actions.emplace_back(sub, [args] {
    SweepOptions options;
    options.technique = args->technique;
    for (const auto& p : args->params) options.parameters.push_back(analysis::parse_sweep_parameter(p));
    EvaluateOptions& eval = options.eval;
    eval.datasets.emplace_back(args->dataset);
    eval.metrics.protocol = parse_protocol(args->protocol);
    eval.save_scores = args->save_scores;
    eval.write_report = !args->no_report;
    eval.threads = args->threads;
    eval.mode = args->resume ? OutputMode::kResume : args->append ? OutputMode::kAppend : OutputMode::kNew;
    eval.out = args->out;
    eval.command_line = invoked_command_line();
    eval.show_progress = true;
    eval.images = args->images;
    const results::SweepDocument doc = run_sweep(options);
    std::printf("%s", pipeline::sweep_table(doc).c_str());
    std::printf("sweep: %s\n", (eval.out / "sweep.json").c_str());
    if (eval.write_report) std::printf("report: %s\n", (eval.out / "report.html").c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
