#include <cstdio>
#include <memory>
#include <string>

#include "vprbench/cli/commands.h"
#include "vprbench/cli/dataset_flags.h"
#include "vprbench/pipeline/export_predictions.h"

namespace vprbench::cli {

void add_export_predictions_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand("export-predictions",
                                 "The top-K refs per query of an evaluation, for VPR-methods-evaluation's tools or "
                                 "hloc's pairs.txt (docs/datasets.md)");
  struct Args {
    std::string outdir, dataset, technique, to, out;
    std::size_t top_k = 0;
    bool force = false;
  };
  auto args = std::make_shared<Args>();
  sub->add_option("outdir", args->outdir, "output folder of `vprbench eval` (results.json, per_query/)")->required();
  sub->add_option("--technique", args->technique, "technique name as in results.json")->required();
  sub->add_option("--dataset", args->dataset, "dataset name (needed when the technique ran on several)");
  sub->add_option("--top-k", args->top_k, "predictions per query (default: all the per-query CSV kept)");
  sub->add_option("--to", args->to, "vpr-methods (a folder of preds/<q>.txt) or pairs (hloc's pairs.txt)")->required();
  sub->add_option("--out", args->out, "the folder (vpr-methods) or file (pairs) to write")->required();
  sub->add_flag("--force", args->force, "replace an existing --out");
  auto dataset_flags = std::make_shared<DatasetFlags>();
  add_dataset_flags(sub, dataset_flags);
  actions.emplace_back(sub, [args, dataset_flags] {
    pipeline::ExportPredictionsOptions options;
    options.outdir = args->outdir;
    options.dataset = args->dataset;
    options.technique = args->technique;
    options.top_k = args->top_k;
    options.to = args->to;
    options.out = args->out;
    options.force = args->force;
    options.load = dataset_flags->options();
    options.command = invoked_command_line();
    const auto s = pipeline::export_predictions(options);
    std::string line = "export-predictions: ";
    line.append(s.technique)
        .append(" on ")
        .append(s.dataset)
        .append(": top ")
        .append(std::to_string(s.top_k))
        .append(" of ")
        .append(std::to_string(s.queries))
        .append(" queries (")
        .append(std::to_string(s.predictions))
        .append(" predictions) -> ")
        .append(s.out.string())
        .append("\n");
    std::fputs(line.c_str(), stdout);
    return 0;
  });
}

}  // namespace vprbench::cli
