#include "vprbench/catalogue/download.h"

#include <algorithm>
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

// What one run fetches: the catalogue's files, or the one archive (the entry's, or --url).
struct DownloadPlanItem {
  CatalogueFile file;
  std::string url;
  fs::path part;
};

std::vector<DownloadPlanItem> download_plan(const DatasetEntry& entry, const DownloadOptions& options,
                                            const fs::path& to) {
  std::vector<DownloadPlanItem> plan;
  if (!options.url.empty()) {
    if (!entry.files.empty())
      throw Error("--url: " + entry.name + " is an entry of " + std::to_string(entry.files.size()) +
                  " files; --url replaces the one archive of a single-file entry (use --catalogue FILE for mirrors)");
    CatalogueFile file;
    file.urls = {options.url};
    file.sha256 = options.sha256 ? options.sha256 : entry.sha256;
    plan.push_back({file, options.url, partial_file_for(to, options.url, entry.name)});
    return plan;
  }
  if (entry.access != "direct") {
    std::string message = entry.name;
    message.append(": no direct download (access: ").append(entry.access).append("; see `vprbench datasets ");
    message.append(entry.name).append("`); fetch the archive's address from there and pass it with --url");
    throw Error(message);
  }
  if (entry.files.empty()) {
    CatalogueFile file;
    file.urls = entry.urls;
    file.size_bytes = entry.size_bytes;
    file.sha256 = options.sha256 ? options.sha256 : entry.sha256;
    plan.push_back({file, entry.urls.front(), partial_file_for(to, entry.urls.front(), entry.name)});
    return plan;
  }
  if (options.sha256)
    throw Error("--sha256: " + entry.name + " is an entry of several files, each with its own checksum");
  for (const auto& file : entry.files)
    plan.push_back({file, file.urls.front(), to / ".partial" / (entry.name + "-" + file.name + ".part")});
  return plan;
}

// Moves everything under `from` into `into`, merging folders; a file both hold is refused (two archives of one
// entry overlapping). `from` is left empty.
void merge_extracted(const fs::path& from, const fs::path& into, const std::string& archive) {
  for (const auto& item : fs::directory_iterator(from)) {
    const fs::path target = into / item.path().filename();
    std::error_code ec;
    const auto target_status = fs::symlink_status(target, ec);
    if (target_status.type() == fs::file_type::not_found) {
      fs::rename(item.path(), target);
    } else if (fs::is_directory(target_status) && !item.is_symlink() && item.is_directory()) {
      merge_extracted(item.path(), target, archive);
    } else {
      throw Error(archive + ": holds " + fs::relative(target, into.parent_path()).string() +
                  ", which an earlier file of the entry holds too");
    }
  }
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
  if (options.to.empty()) throw Error("--to: a destination folder is needed");
  const fs::path to = fs::absolute(options.to).lexically_normal();
  std::vector<DownloadPlanItem> plan = download_plan(entry, options, to);
  const fs::path final_dir = to / entry.name;
  std::error_code ec;
  if (fs::exists(final_dir, ec)) throw Error(final_dir.string() + ": already exists; remove it or choose another --to");
  ensure_writable_folder(to);
  ensure_writable_folder(to / ".partial");
  const auto remove_parts = [&] {
    for (const auto& item : plan) fs::remove(item.part, ec);
    fs::remove(to / ".partial", ec);  // only when empty: other downloads may be resuming there
  };

  // Every file fetched first: an interrupted transfer keeps what arrived of it (and the complete files before
  // it), so that the next run resumes where this one stopped.
  DownloadOutcome outcome;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const auto& item = plan[i];
    FetchOptions fetch;
    fetch.max_attempts = options.max_attempts;
    fetch.progress = options.progress;
    fetch.progress_label = std::string("download ").append(entry.name);
    if (plan.size() > 1)
      fetch.progress_label.append(" ")
          .append(item.file.name)
          .append(" (")
          .append(std::to_string(i + 1))
          .append("/")
          .append(std::to_string(plan.size()))
          .append(")");
    fetch.note = note;
    FetchResult fetched;
    try {
      fetched = fetch_resumable(item.url, item.part, fetch);
    } catch (const Error&) {
      // An empty file (no connection) is no use to a resume.
      if (fs::file_size(item.part, ec) == 0 && !ec) fs::remove(item.part, ec);
      fs::remove(to / ".partial", ec);
      throw;
    }
    DownloadedFile done;
    done.name = item.file.name.empty() ? item.part.filename().string() : item.file.name;
    done.url = item.url;
    done.bytes = fetched.bytes;
    done.attempts = fetched.attempts;
    done.resumed_from = fetched.resumed_from;
    done.extracted = item.file.extract;
    outcome.files.push_back(done);
  }

  // Then every checksum, before anything is extracted.
  for (std::size_t i = 0; i < plan.size(); ++i) {
    auto& done = outcome.files[i];
    done.sha256 = sha256_file_hex(plan[i].part);
    if (const auto& expected = plan[i].file.sha256) {
      if (done.sha256 != *expected) {
        fs::remove(plan[i].part, ec);  // complete, and wrong: no use to a resume
        fs::remove(to / ".partial", ec);
        std::string message = entry.name;
        message.append(": checksum mismatch for ").append(done.url).append(" (sha256 ").append(done.sha256);
        message.append(", expected ").append(*expected).append("); the download was removed, nothing was extracted");
        throw Error(message);
      }
      done.checksum_verified = true;
    } else {
      std::string line = "warning: ";
      line.append(entry.name).append(": the catalogue has no sha256 for ");
      line.append(plan.size() > 1 ? done.name : std::string("this archive"));
      line.append(", so it is not verified (sha256 ").append(done.sha256).append(")");
      note(line);
    }
  }

  // Extract beside the destination, on the same file system, so that the final rename is atomic.
  const fs::path staging = to / std::string(".extract-").append(entry.name);
  fs::remove_all(staging, ec);  // what a killed earlier run left
  try {
    if (plan.size() == 1 && plan.front().file.extract) {
      outcome.entries = extract_archive_safely(plan.front().part, staging).entries;
    } else {
      fs::create_directories(staging);
      for (std::size_t i = 0; i < plan.size(); ++i) {
        const auto& item = plan[i];
        if (!item.file.extract) {
          const fs::path target = staging / item.file.name;
          if (fs::exists(fs::symlink_status(target, ec)))
            throw Error(item.url + ": " + item.file.name + " is also a name an archive of the entry holds");
          fs::copy_file(item.part, target);
          ++outcome.entries;
          continue;
        }
        const fs::path one = to / std::string(".extract-").append(entry.name).append("-").append(std::to_string(i));
        fs::remove_all(one, ec);
        outcome.entries += extract_archive_safely(item.part, one).entries;
        try {
          merge_extracted(one, staging, item.url);
        } catch (...) {
          fs::remove_all(one, ec);
          throw;
        }
        fs::remove_all(one, ec);
      }
    }
  } catch (const Error&) {
    fs::remove_all(staging, ec);
    remove_parts();
    throw;
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(staging, ec);
    remove_parts();
    throw Error(e.path1().string() + ": cannot place the downloaded files (" + e.code().message() + ")");
  }
  fs::rename(staging, final_dir, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove_all(staging, ec);
    throw Error(final_dir.string() + ": cannot move the extracted folder into place (" + reason + ")");
  }
  remove_parts();

  outcome.dataset_dir = final_dir;
  outcome.url = outcome.files.front().url;
  outcome.sha256 = outcome.files.front().sha256;
  outcome.checksum_verified = true;
  for (const auto& f : outcome.files) {
    outcome.bytes += f.bytes;
    outcome.attempts += f.attempts;
    outcome.resumed_from = std::max(outcome.resumed_from, f.resumed_from);
    outcome.checksum_verified = outcome.checksum_verified && f.checksum_verified;
  }
  return outcome;
}

}  // namespace vprbench::catalogue
