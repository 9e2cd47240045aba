#include "vprbench/catalogue/download.h"

#include <cctype>
#include <cstdio>
#include <fstream>

#include "vprbench/catalogue/http_fetch.h"
#include "vprbench/catalogue/safe_extract.h"
#include "vprbench/catalogue/sha256.h"
#include "vprbench/core/error.h"

namespace vprbench::catalogue {

namespace fs = std::filesystem;

namespace {

std::string download_file_name(const std::string& url, const std::string& dataset_name) {
  std::string path = url.substr(0, url.find_first_of("?#"));
  const auto scheme = path.find("://");
  if (scheme != std::string::npos) path = path.substr(scheme + 3);
  const auto slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? "" : path.substr(slash + 1);
  for (auto& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  if (name.empty() || name.find_first_not_of('.') == std::string::npos) name = dataset_name + ".archive";
  return name;
}

// Creates the folder and proves it writable with a probe file, so that a read-only --to fails before any
// transfer starts.
void ensure_writable_folder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir.string() + ": cannot create the folder (" + ec.message() + ")");
  const auto probe = dir / ".vprbench-write-test";
  {
    std::ofstream out(probe);
    if (!out) throw Error(dir.string() + ": not writable (cannot create files there)");
  }
  fs::remove(probe, ec);
}

}  // namespace

fs::path partial_file_for(const fs::path& to, const std::string& url, const std::string& dataset_name) {
  return to / ".partial" / (download_file_name(url, dataset_name) + ".part");
}

DownloadOutcome download_dataset(const DatasetEntry& entry, const DownloadOptions& options) {
  const auto note = [&](const std::string& line) {
    if (options.note)
      options.note(line);
    else
      std::fprintf(stderr, "%s\n", line.c_str());
  };
  std::string url = options.url;
  if (url.empty()) {
    if (entry.access != "direct") {
      std::string message = entry.name;
      message.append(": no direct download (access: ").append(entry.access).append("; see `vprbench datasets ");
      message.append(entry.name).append("`); fetch the archive's address from there and pass it with --url");
      throw Error(message);
    }
    url = entry.urls.front();
  }
  if (options.to.empty()) throw Error("--to: a destination folder is needed");
  const fs::path to = fs::absolute(options.to).lexically_normal();
  const fs::path final_dir = to / entry.name;
  std::error_code ec;
  if (fs::exists(final_dir, ec)) throw Error(final_dir.string() + ": already exists; remove it or choose another --to");
  ensure_writable_folder(to);
  ensure_writable_folder(to / ".partial");

  const fs::path part = partial_file_for(to, url, entry.name);
  FetchOptions fetch;
  fetch.max_attempts = options.max_attempts;
  fetch.progress = options.progress;
  fetch.progress_label = std::string("download ").append(entry.name);
  fetch.note = note;
  FetchResult fetched;
  try {
    fetched = fetch_resumable(url, part, fetch);
  } catch (const Error&) {
    // Keep what arrived, for the next run to resume; an empty file (no connection) is no use to it.
    if (fs::file_size(part, ec) == 0 && !ec) {
      fs::remove(part, ec);
      fs::remove(to / ".partial", ec);
    }
    throw;
  }

  DownloadOutcome outcome;
  outcome.url = url;
  outcome.bytes = fetched.bytes;
  outcome.attempts = fetched.attempts;
  outcome.resumed_from = fetched.resumed_from;
  outcome.sha256 = sha256_file_hex(part);
  const auto expected = options.sha256 ? options.sha256 : entry.sha256;
  if (expected) {
    if (outcome.sha256 != *expected) {
      fs::remove(part, ec);
      fs::remove(to / ".partial", ec);
      std::string message = entry.name;
      message.append(": checksum mismatch for ").append(url).append(" (sha256 ").append(outcome.sha256);
      message.append(", expected ").append(*expected).append("); the download was removed, nothing was extracted");
      throw Error(message);
    }
    outcome.checksum_verified = true;
  } else {
    std::string line = "warning: ";
    line.append(entry.name).append(": the catalogue has no sha256 for this archive, so it is not verified (sha256 ");
    line.append(outcome.sha256).append(")");
    note(line);
  }

  // Extract beside the destination, on the same file system, so that the final rename is atomic.
  const fs::path staging = to / std::string(".extract-").append(entry.name);
  fs::remove_all(staging, ec);  // what a killed earlier run left
  try {
    outcome.entries = extract_archive_safely(part, staging).entries;
  } catch (const Error&) {
    fs::remove(part, ec);
    fs::remove(to / ".partial", ec);
    throw;
  }
  fs::rename(staging, final_dir, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove_all(staging, ec);
    throw Error(final_dir.string() + ": cannot move the extracted folder into place (" + reason + ")");
  }
  fs::remove(part, ec);
  fs::remove(to / ".partial", ec);  // only when empty: other downloads may be resuming there
  outcome.dataset_dir = final_dir;
  return outcome;
}

}  // namespace vprbench::catalogue
