#include <cstdio>
#include <string>

#include "vprbench/cli/commands.h"
#include "vprbench/dataset/dataset_layouts.h"
#include "vprbench/dataset/ground_truth_formats.h"
#include "vprbench/dataset/variations/variation_layouts.h"
#include "vprbench/dataset/writers/dataset_writers.h"

namespace vprbench::cli {

namespace {

std::string comma_list(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

}  // namespace

void add_formats_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "formats",
      "List the dataset layouts, ground-truth formats and variation-set layouts vprbench reads, and the writers "
      "of `vprbench convert`");
  actions.emplace_back(sub, [] {
    std::printf("Dataset layouts (each folder fits one; --format NAME forces one):\n");
    for (const auto& layout : dataset_layouts())
      std::printf("%s\n    %s\n    looks for: %s\n", layout.name.c_str(), layout.description.c_str(),
                  layout.looks_for.c_str());
    std::printf("\nGround-truth formats (a dataset's file is the first found of %s;\nits contents pick the format):\n",
                comma_list(ground_truth_file_names()).c_str());
    for (const auto& format : ground_truth_formats())
      std::printf("%s\n    %s\n    files: %s\n", format.name.c_str(), format.description.c_str(),
                  comma_list(format.file_names).c_str());
    std::printf(
        "\nVariation-set layouts (vprbench invariance; exactly one must fit a folder, or name it with --layout):\n");
    for (const auto& layout : variation_layouts())
      std::printf("%s\n    %s\n    looks for: %s\n", layout.name.c_str(), layout.description.c_str(),
                  layout.looks_for.c_str());
    std::printf("\nDataset writers (vprbench convert --to NAME; any layout above can be converted):\n");
    for (const auto& writer : dataset_writers())
      std::printf("%s\n    %s\n    writes: %s\n", writer.name.c_str(), writer.description.c_str(),
                  writer.writes.c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
