#include <cstdio>
#include <memory>
#include <string>

#include "vprbench/cli/commands.h"
#include "vprbench/cli/dataset_flags.h"
#include "vprbench/dataset/writers/dataset_writers.h"
#include "vprbench/pipeline/convert.h"

namespace vprbench::cli {

void add_convert_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "convert", "Write a dataset of any layout as another layout: vprbench, gmberton or csv (docs/datasets.md)");
  struct Args {
    std::string from, to, out;
    bool copy = false, force = false;
  };
  auto args = std::make_shared<Args>();
  std::string writers;
  for (const auto& writer : dataset_writers()) writers += (writers.empty() ? "" : ", ") + writer.name;
  auto* from_option =
      sub->add_option("--from", args->from, "source dataset folder, in any layout `vprbench formats` lists");
  sub->add_option("--to", args->to, "the layout to write: " + writers)->required();
  sub->add_option("--out", args->out, "output folder (new or empty)")->required();
  sub->add_flag("--copy", args->copy, "copy the images instead of linking to them");
  sub->add_flag("--force", args->force, "replace what an earlier convert wrote in --out");
  auto dataset_flags = std::make_shared<DatasetFlags>();
  add_dataset_flags(sub, dataset_flags, from_option);
  actions.emplace_back(sub, [args, dataset_flags] {
    pipeline::ConvertOptions options;
    options.from = dataset_flags->loose() ? dataset_flags->loose_dataset_path() : std::filesystem::path(args->from);
    options.to = args->to;
    options.out = args->out;
    options.copy_images = args->copy;
    options.force = args->force;
    options.load = dataset_flags->options();
    options.command = invoked_command_line();
    const pipeline::ConvertSummary s = pipeline::convert_dataset(options);
    std::string line = "convert: ";
    line.append(options.from.string())
        .append(" (")
        .append(s.source_layout)
        .append(", ")
        .append(std::to_string(s.queries))
        .append(" queries, ")
        .append(std::to_string(s.refs))
        .append(" refs) -> ")
        .append(s.out.string())
        .append(" (")
        .append(s.to)
        .append(", ")
        .append(std::to_string(s.images_placed))
        .append(s.images_placed == 0 ? " images"
                : args->copy         ? " images copied"
                                     : " images linked")
        .append(")\n");
    std::fputs(line.c_str(), stdout);
    return 0;
  });
}

}  // namespace vprbench::cli
