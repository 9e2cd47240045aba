#include <cstdint>
#include <cstdio>

#include "vprbench/cli/commands.h"
#include "vprbench/cli/run_flags.h"
#include "vprbench/pipeline/sweep.h"
#include "vprbench/pipeline/sweep_console.h"

namespace vprbench::cli {

void add_sweep_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "sweep", "Run one technique once per value of a spec parameter (e.g. hog cell=8,16,32): accuracy, size, time");
  struct Args {
    std::string dataset, technique;
    std::vector<std::string> params;
    bool save_scores = false;
  };
  auto args = std::make_shared<Args>();
  auto run = std::make_shared<RunFlags>();
  sub->add_option("--dataset", args->dataset, "dataset folder in the VPR-Bench template")->required();
  sub->add_option("--technique", args->technique,
                  "base technique spec; its other parameters as usual, e.g. hog or cohog:et=0.5")
      ->required();
  sub->add_option("--param", args->params,
                  "NAME=V1,V2,...: the parameter to sweep (see `vprbench techniques`); repeat it to step further "
                  "parameters in lockstep, e.g. --param cell=8,16 --param block=16,32")
      ->required();
  sub->add_flag("--save-scores", args->save_scores, "also write scores/<dataset>/<run>.npy (Q x R float32)");
  add_run_flags(sub, run, kProtocolFlag | kThreadsFlag | kImageFlags | kResumeFlag | kAppendFlag | kNoReportFlag,
                "sweep", "sweep.json, sweep.csv and the evaluation of each value");
  actions.emplace_back(sub, [args, run] {
    SweepOptions options;
    options.technique = args->technique;
    for (const auto& p : args->params) options.parameters.push_back(analysis::parse_sweep_parameter(p));
    EvaluateOptions& eval = options.eval;
    run->apply(eval);
    eval.datasets.emplace_back(args->dataset);
    eval.save_scores = args->save_scores;
    eval.command_line = invoked_command_line();
    eval.show_progress = true;
    const results::SweepDocument doc = run_sweep(options);
    std::printf("%s", pipeline::sweep_table(doc).c_str());
    std::printf("sweep: %s\n", (eval.out / "sweep.json").c_str());
    if (eval.write_report) std::printf("report: %s\n", (eval.out / "report.html").c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
