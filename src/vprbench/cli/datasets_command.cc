#include <cstdio>
#include <memory>
#include <string>

#include "vprbench/catalogue/catalogue.h"
#include "vprbench/cli/commands.h"
#include "vprbench/core/text_table.h"

namespace vprbench::cli {

namespace {

void print_dataset_entry(const catalogue::DatasetEntry& entry) {
  std::printf("%s\n    %s\n", entry.name.c_str(), entry.description.c_str());
  std::printf("    format:  %s\n", entry.format.c_str());
  std::printf("    access:  %s\n", entry.access.c_str());
  std::printf("    size:    %s\n", catalogue::size_text(entry.total_size()).c_str());
  std::printf("    licence: %s\n", entry.licence ? entry.licence->c_str() : "unknown");
  if (entry.files.empty()) std::printf("    sha256:  %s\n", entry.sha256 ? entry.sha256->c_str() : "unknown");
  std::printf(entry.files.empty() ? "    urls (mirrors, in order):\n" : "    urls (where the files come from):\n");
  for (const auto& url : entry.urls) std::printf("      %s\n", url.c_str());
  if (!entry.files.empty()) std::printf("    files (%zu, every one fetched by `download`):\n", entry.files.size());
  for (const auto& file : entry.files) {
    std::printf("      %s (%s, %s), sha256 %s\n", file.name.c_str(), catalogue::size_text(file.size_bytes).c_str(),
                file.extract ? "archive" : "plain file", file.sha256 ? file.sha256->c_str() : "unknown");
    for (const auto& url : file.urls) std::printf("        %s\n", url.c_str());
  }
}

}  // namespace

void add_datasets_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand("datasets", "List the dataset catalogue, or show one entry with its URLs");
  auto name = std::make_shared<std::string>();
  auto catalogue_file = std::make_shared<std::string>();
  sub->add_option("name", *name, "show this entry in full (case-insensitive)");
  sub->add_option("--catalogue", *catalogue_file,
                  "list the entries of this JSON file (data/datasets.json's schema) instead of the built-in catalogue");
  actions.emplace_back(sub, [name, catalogue_file] {
    const std::vector<catalogue::DatasetEntry> from_file = catalogue_file->empty()
                                                               ? std::vector<catalogue::DatasetEntry>{}
                                                               : catalogue::read_catalogue_file(*catalogue_file);
    const auto& entries = catalogue_file->empty() ? catalogue::builtin_catalogue() : from_file;
    if (!name->empty()) {
      print_dataset_entry(catalogue::find_dataset(entries, *name));
      return 0;
    }
    std::vector<std::vector<std::string>> rows = {{"name", "format", "access", "size", "licence", "sha256"}};
    std::size_t known = 0;
    for (const auto& entry : entries) {
      known += entry.checksums_known() ? 1 : 0;
      rows.push_back({entry.name, entry.format, entry.access, catalogue::size_text(entry.total_size()),
                      entry.licence ? *entry.licence : "unknown",
                      entry.checksums_known() ? (entry.files.empty() ? "known" : "known (every file)") : "unknown"});
    }
    std::printf("%s", text_table(rows).c_str());
    std::printf(
        "\n%zu datasets, %zu with a known sha256. `vprbench datasets NAME` shows one with its URLs;\n"
        "`vprbench download NAME --to DIR [--url URL]` fetches, verifies and extracts it.\n",
        entries.size(), known);
    return 0;
  });
}

}  // namespace vprbench::cli
