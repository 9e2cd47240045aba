#include <cctype>
#include <cstdio>
#include <memory>
#include <string>

#include "vprbench/catalogue/catalogue.h"
#include "vprbench/catalogue/download.h"
#include "vprbench/cli/commands.h"
#include "vprbench/core/error.h"

namespace vprbench::cli {

namespace {

struct DownloadFlags {
  std::string name;
  std::string to;
  std::string url;
  std::string sha256;
  bool no_progress = false;
};

}  // namespace

void add_download_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "download", "Download a catalogue dataset (resuming), verify its sha256 and extract it into DIR/NAME");
  auto flags = std::make_shared<DownloadFlags>();
  sub->add_option("name", flags->name, "the catalogue entry (`vprbench datasets` lists them)")->required();
  sub->add_option("--to", flags->to, "the folder that receives NAME/ (created when absent)")->required();
  sub->add_option("--url", flags->url, "fetch from this address instead of the catalogue's (a mirror, a shared file)");
  sub->add_option("--sha256", flags->sha256, "expect this sha256 (64 hex digits) instead of the catalogue's");
  sub->add_flag("--no-progress", flags->no_progress, "no progress line on stderr");
  actions.emplace_back(sub, [flags] {
    const auto& entry = catalogue::find_dataset(catalogue::builtin_catalogue(), flags->name);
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
    std::printf("format: %s (read it with --dataset %s)\n", entry.format.c_str(), outcome.dataset_dir.c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
