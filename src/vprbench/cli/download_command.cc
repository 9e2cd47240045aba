#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "vprbench/catalogue/catalogue.h"
#include "vprbench/catalogue/download.h"
#include "vprbench/cli/commands.h"
#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset_layouts.h"
#include "vprbench/dataset/writers/dataset_writers.h"
#include "vprbench/pipeline/convert.h"

namespace vprbench::cli {

namespace {

struct DownloadFlags {
  std::string name;
  std::string to;
  std::string url;
  std::string sha256;
  std::string catalogue_file;  // --catalogue FILE instead of the built-in data/datasets.json
  std::string convert;         // --convert vprbench|gmberton|csv: convert after extracting
  bool copy = false;           // --copy: the converted folder copies the images
  bool no_progress = false;
};

// The folder a conversion reads: the extracted one, or the one folder it holds alone (an archive of
// "Corridor/query/..." extracts to DIR/Corridor/Corridor/).
std::filesystem::path downloaded_dataset_folder(const std::filesystem::path& dir) {
  std::filesystem::path only;
  std::size_t count = 0;
  for (const auto& item : std::filesystem::directory_iterator(dir)) {
    ++count;
    only = item.path();
  }
  std::error_code ec;
  return count == 1 && std::filesystem::is_directory(std::filesystem::symlink_status(only, ec)) ? only : dir;
}

}  // namespace

void add_download_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "download",
      "Download a catalogue dataset (resuming; every file of it), verify its sha256 and extract it into DIR/NAME, "
      "then convert it when asked");
  auto flags = std::make_shared<DownloadFlags>();
  sub->add_option("name", flags->name, "the catalogue entry (`vprbench datasets` lists them)")->required();
  sub->add_option("--to", flags->to, "the folder that receives NAME/ (created when absent)")->required();
  sub->add_option("--url", flags->url, "fetch from this address instead of the catalogue's (a mirror, a shared file)");
  sub->add_option("--sha256", flags->sha256, "expect this sha256 (64 hex digits) instead of the catalogue's");
  sub->add_option("--catalogue", flags->catalogue_file,
                  "read the entries from this JSON file (data/datasets.json's schema) instead of the built-in "
                  "catalogue");
  std::string writers;
  for (const auto& writer : dataset_writers()) writers += (writers.empty() ? "" : ", ") + writer.name;
  sub->add_option("--convert", flags->convert,
                  "after extracting, convert the dataset into DIR/NAME-FORMAT, as `vprbench convert` does: " + writers);
  sub->add_flag("--copy", flags->copy, "with --convert: copy the images instead of linking to them");
  sub->add_flag("--no-progress", flags->no_progress, "no progress line on stderr");
  actions.emplace_back(sub, [flags] {
    if (flags->copy && flags->convert.empty()) throw Error("--copy: only with --convert");
    // An unknown --convert fails before any transfer.
    if (!flags->convert.empty()) (void)dataset_writer_named(flags->convert);
    const std::vector<catalogue::DatasetEntry> from_file = flags->catalogue_file.empty()
                                                               ? std::vector<catalogue::DatasetEntry>{}
                                                               : catalogue::read_catalogue_file(flags->catalogue_file);
    const auto& entry = catalogue::find_dataset(
        flags->catalogue_file.empty() ? catalogue::builtin_catalogue() : from_file, flags->name);
    catalogue::DownloadOptions options;
    options.to = flags->to;
    options.url = flags->url;
    options.progress = !flags->no_progress;
    if (!flags->sha256.empty()) {
      std::string hex = flags->sha256;
      for (auto& c : hex) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (hex.size() != 64 || hex.find_first_not_of("0123456789abcdef") != std::string::npos)
        throw Error("--sha256: \"" + flags->sha256 + "\" is not 64 hex digits");
      options.sha256 = hex;
    }
    const auto outcome = catalogue::download_dataset(entry, options);
    std::string resumed;
    if (outcome.resumed_from) resumed.append(", resumed from byte ").append(std::to_string(outcome.resumed_from));
    std::printf("%s: %llu bytes from %s in %d attempt%s%s, sha256 %s (%s), %zu entries extracted into %s\n",
                entry.name.c_str(), static_cast<unsigned long long>(outcome.bytes), outcome.url.c_str(),
                outcome.attempts, outcome.attempts == 1 ? "" : "s", resumed.c_str(), outcome.sha256.c_str(),
                outcome.checksum_verified ? "verified" : "not verified: unknown", outcome.entries,
                outcome.dataset_dir.c_str());
    for (const auto& file : outcome.files)
      if (outcome.files.size() > 1)
        std::printf("  %s: %llu bytes from %s, sha256 %s (%s)%s\n", file.name.c_str(),
                    static_cast<unsigned long long>(file.bytes), file.url.c_str(), file.sha256.c_str(),
                    file.checksum_verified ? "verified" : "not verified: unknown",
                    file.extracted ? ", extracted" : ", placed as it is");
    if (flags->convert.empty()) {
      std::printf("format: %s (read it with --dataset %s)\n", entry.format.c_str(), outcome.dataset_dir.c_str());
      return 0;
    }
    // The same conversion as `vprbench convert`, read with the entry's layout (no detection needed).
    pipeline::ConvertOptions convert;
    convert.from = downloaded_dataset_folder(outcome.dataset_dir);
    convert.to = flags->convert;
    convert.out = outcome.dataset_dir.parent_path() / (entry.name + "-" + flags->convert);
    convert.copy_images = flags->copy;
    for (const auto& layout : dataset_layouts())
      if (layout.name == entry.format) convert.load.format = entry.format;  // else detected
    convert.command = invoked_command_line();
    const pipeline::ConvertSummary s = pipeline::convert_dataset(convert);
    std::printf("converted: %s (%s, %zu queries, %zu refs) -> %s (%s, %zu images %s)\n", outcome.dataset_dir.c_str(),
                s.source_layout.c_str(), s.queries, s.refs, s.out.c_str(), s.to.c_str(), s.images_placed,
                flags->copy ? "copied" : "linked");
    return 0;
  });
}

}  // namespace vprbench::cli
