#pragma once
// The dataset catalogue: what `vprbench datasets` lists and `vprbench download` fetches. The entries live in
// data/datasets.json, embedded into the binary at build time, so an installed vprbench needs no data files.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vprbench::catalogue {

// One file of an entry with several (images, a second archive, a metadata file), each fetched, resumed and
// checked on its own.
struct CatalogueFile {
  std::string name;               // the name it is saved under (and, when not extracted, its name in the dataset)
  std::vector<std::string> urls;  // mirrors, in order
  std::optional<std::uint64_t> size_bytes;
  std::optional<std::string> sha256;
  bool extract = true;  // an archive extracted into the dataset folder; false: the file is put there as it is
};

struct DatasetEntry {
  std::string name;
  std::string description;
  std::string format;  // the dataset layout that reads it once extracted (`vprbench formats`)
  // How the URLs can be used: "direct" (each URL is the archive, mirrors in order), "share" (a shared
  // folder holding this dataset among others), "request", "login" or "script" (see data/datasets.json).
  std::string access;
  std::vector<std::string> urls;
  std::optional<std::uint64_t> size_bytes;  // unknown: nullopt, shown as "unknown"
  std::optional<std::string> licence;
  std::optional<std::string> sha256;  // 64 lower-case hex digits of the archive, when known
  // An entry of several files ("files" in the JSON; access must be "direct"): `download` fetches them all. `urls`
  // then lists the pages they come from, and size_bytes/sha256 are per file (null on the entry).
  std::vector<CatalogueFile> files;

  // Every file's sha256 is known (the one archive's, or each of `files`).
  bool checksums_known() const;
  // The entry's size: its own, or the sum over `files` when every one is known.
  std::optional<std::uint64_t> total_size() const;
};

// Parses a catalogue document strictly: every field present, of its type; `source` names it in errors
// ("data/datasets.json: datasets[3].sha256: ...").
std::vector<DatasetEntry> parse_catalogue(const std::string& json_text, const std::string& source);

// The catalogue built into this binary (parsed once).
const std::vector<DatasetEntry>& builtin_catalogue();

// A catalogue file of the same schema (`--catalogue FILE`: a mirror list of one's own, or a test's entries).
// Throws vprbench::Error naming the file when it cannot be read or parsed.
std::vector<DatasetEntry> read_catalogue_file(const std::string& file);

// The entry of that name (case-insensitive), or vprbench::Error listing the known names.
const DatasetEntry& find_dataset(const std::vector<DatasetEntry>& entries, const std::string& name);

// "1.5 GiB", "812 KiB", "unknown".
std::string size_text(const std::optional<std::uint64_t>& bytes);

}  // namespace vprbench::catalogue
