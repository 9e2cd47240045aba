#pragma once
// `vprbench download`: fetch a catalogue entry's archive (resuming), verify its sha256, extract it safely into
// a temporary folder beside the destination, then rename that into place.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/catalogue/catalogue.h"

namespace vprbench::catalogue {

struct DownloadOptions {
  std::filesystem::path to;           // the dataset lands in to/<entry name>
  std::string url;                    // overrides the entry's URLs (a mirror, or a file of a "share")
  std::optional<std::string> sha256;  // overrides the entry's checksum
  bool progress = true;
  int max_attempts = 5;
  std::function<void(const std::string&)> note;  // warnings and resume notes; stderr when empty
};

// One fetched file of an entry.
struct DownloadedFile {
  std::string name, url;
  std::uint64_t bytes = 0;
  std::string sha256;
  bool checksum_verified = false;
  int attempts = 0;
  std::uint64_t resumed_from = 0;
  bool extracted = true;
};

struct DownloadOutcome {
  std::filesystem::path dataset_dir;
  // For the one archive of a single-file entry, as below; for an entry of several files, the first file's url and
  // sha256, bytes/attempts/entries summed, resumed_from the largest, checksum_verified only when every file's was.
  std::string url;
  std::uint64_t bytes = 0;
  std::string sha256;  // of the archive as downloaded
  bool checksum_verified = false;
  int attempts = 0;
  std::uint64_t resumed_from = 0;
  std::size_t entries = 0;
  std::vector<DownloadedFile> files;  // every file, in the catalogue's order
};

// The partial file for a URL: to/.partial/<last path component, sanitised>.part.
std::filesystem::path partial_file_for(const std::filesystem::path& to, const std::string& url,
                                       const std::string& dataset_name);

// An entry of several files (DatasetEntry::files) has each fetched (resumable, each into its own partial file)
// and checked before any is extracted; the archives are extracted side by side into one folder (two holding
// the same file name is refused), the plain files put beside them. --url replaces the one archive of a
// single-file entry only.
//
// Throws vprbench::Error (one line) when the entry has no direct URL and none is given, the destination exists
// or is not writable, the download fails, the checksum differs, or extraction refuses the archive. A failed
// checksum or extraction removes the downloaded file (it is complete, and wrong); an interrupted transfer keeps
// it, so that the next run resumes.
DownloadOutcome download_dataset(const DatasetEntry& entry, const DownloadOptions& options);

}  // namespace vprbench::catalogue
