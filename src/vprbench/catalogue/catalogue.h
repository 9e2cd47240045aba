#pragma once
// The dataset catalogue: what `vprbench datasets` lists and `vprbench download` fetches. The entries live in
// data/datasets.json, embedded into the binary at build time, so an installed vprbench needs no data files.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vprbench::catalogue {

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
};

// Parses a catalogue document strictly: every field present, of its type; `source` names it in errors
// ("data/datasets.json: datasets[3].sha256: ...").
std::vector<DatasetEntry> parse_catalogue(const std::string& json_text, const std::string& source);

// The catalogue built into this binary (parsed once).
const std::vector<DatasetEntry>& builtin_catalogue();

// The entry of that name (case-insensitive), or vprbench::Error listing the known names.
const DatasetEntry& find_dataset(const std::vector<DatasetEntry>& entries, const std::string& name);

// "1.5 GiB", "812 KiB", "unknown".
std::string size_text(const std::optional<std::uint64_t>& bytes);

}  // namespace vprbench::catalogue
