// fetch_resumable: transfers through the HTTP plugin (http_transfer_plugin_api.h, dlopened on the first download),
// resumed from the part file's size until the file is whole or the attempts run out.
#include "vprbench/catalogue/http_fetch.h"

#include <cstdio>
#include <optional>

#include "vprbench/catalogue/http_transfer_plugin_api.h"
#include "vprbench/core/error.h"
#include "vprbench/core/plugin_paths.h"
#include "vprbench/core/progress.h"

namespace vprbench::catalogue {

namespace fs = std::filesystem;

namespace {

// $VPRBENCH_HTTP_PLUGIN (that file only), or beside the executable, or in the build folder (core/plugin_paths.h).
const HttpPluginApi& http_plugin(const std::string& url) {
  static const LoadedPlugin loaded = load_plugin({"VPRBENCH_HTTP_PLUGIN", kHttpPluginFile, /*env_only=*/true},
                                                 "vprbench_http_plugin_api", kHttpPluginAbi, "libcurl");
  if (!loaded.api) throw Error(url + ": downloading needs " + loaded.why_not);
  return *static_cast<const HttpPluginApi*>(loaded.api);
}

// The progress line of one transfer, in KiB, made when the size is first known.
struct TransferProgress {
  const FetchOptions* options = nullptr;
  std::optional<Progress> progress;
  std::size_t kib = 0;
};

void on_transfer_progress(void* user, std::uint64_t total, std::uint64_t now) {
  auto& p = *static_cast<TransferProgress*>(user);
  if (!p.options->progress) return;
  const auto kib = static_cast<std::size_t>(now / 1024);
  if (!p.progress) {
    p.progress.emplace(p.options->progress_label, "KiB", static_cast<std::size_t>(total / 1024),
                       ProgressStyle::for_stderr(true));
    p.progress->advance(kib);
    p.kib = kib;
  }
  if (kib > p.kib) {
    p.progress->advance(kib - p.kib);
    p.kib = kib;
  }
}

std::uint64_t file_size_or_zero(const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  return ec ? 0 : static_cast<std::uint64_t>(size);
}

}  // namespace

FetchResult fetch_resumable(const std::string& url, const fs::path& part_file, const FetchOptions& options) {
  using Outcome = HttpTransferResult::Outcome;
  const HttpPluginApi& http = http_plugin(url);
  const auto note = [&](const std::string& line) {
    if (options.note)
      options.note(line);
    else
      std::fprintf(stderr, "%s\n", line.c_str());
  };
  FetchResult result;
  for (int attempt_number = 1;; ++attempt_number) {
    HttpTransferRequest request;
    request.url = url;
    request.part_file = part_file.string();
    request.offset = file_size_or_zero(part_file);
    request.connect_timeout_s = options.connect_timeout_s;
    request.stall_timeout_s = options.stall_timeout_s;
    TransferProgress progress;
    progress.options = &options;
    request.on_progress = on_transfer_progress;
    request.user = &progress;
    if (request.offset > result.resumed_from) result.resumed_from = request.offset;
    HttpTransferResult outcome;
    http.transfer(request, &outcome);
    if (progress.progress && outcome.error.empty() && outcome.outcome == Outcome::kDone) progress.progress->finish();
    progress.progress.reset();
    result.attempts = attempt_number;
    if (!outcome.error.empty()) throw Error(outcome.error);
    if (outcome.outcome == Outcome::kDone) {
      result.bytes = file_size_or_zero(part_file);
      return result;
    }
    if (outcome.outcome == Outcome::kRangeNotSatisfiable) {
      // The range starts at or past the end: the partial file already holds everything.
      result.bytes = request.offset;
      return result;
    }
    if (outcome.outcome == Outcome::kRangeIgnored && attempt_number < options.max_attempts) {
      // libcurl stops when the answer to a Range request is the whole file (200): begin again from byte 0.
      std::error_code ec;
      fs::remove(part_file, ec);
      std::string line = "download: ";
      line.append(url).append(": the server ignores Range requests; starting again from byte 0");
      note(line);
      continue;
    }
    const bool interrupted = outcome.outcome == Outcome::kInterrupted;
    if (interrupted && attempt_number < options.max_attempts) {
      std::string line = "download: ";
      line.append(url).append(": interrupted after ").append(std::to_string(file_size_or_zero(part_file)));
      line.append(" bytes (").append(outcome.reason).append("); resuming (attempt ");
      line.append(std::to_string(attempt_number + 1)).append(" of ").append(std::to_string(options.max_attempts));
      line.append(")");
      note(line);
      continue;
    }
    std::string message = url;
    message.append(": download failed (").append(outcome.reason).append(")");
    if (interrupted)
      message.append(" after ").append(std::to_string(attempt_number)).append(" attempts; run again to resume");
    throw Error(message);
  }
}

}  // namespace vprbench::catalogue
