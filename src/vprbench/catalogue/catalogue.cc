#include "vprbench/catalogue/catalogue.h"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vprbench/catalogue/datasets_json.h"
#include "vprbench/core/error.h"

namespace vprbench::catalogue {

namespace {

using nlohmann::json;

const json& catalogue_field(const json& object, const std::string& key, const std::string& where) {
  if (!object.contains(key)) throw Error(where + ": missing field \"" + key + "\"");
  return object.at(key);
}

std::string catalogue_string(const json& object, const std::string& key, const std::string& where) {
  const auto& value = catalogue_field(object, key, where);
  if (!value.is_string() || value.get<std::string>().empty())
    throw Error(where + "." + key + ": must be a non-empty string");
  return value.get<std::string>();
}

std::optional<std::string> catalogue_optional_string(const json& object, const std::string& key,
                                                     const std::string& where) {
  const auto& value = catalogue_field(object, key, where);
  if (value.is_null()) return std::nullopt;
  if (!value.is_string() || value.get<std::string>().empty())
    throw Error(where + "." + key + ": must be a non-empty string or null (unknown)");
  return value.get<std::string>();
}

bool is_sha256_hex(const std::string& text) {
  if (text.size() != 64) return false;
  for (char c : text)
    if (!std::isdigit(static_cast<unsigned char>(c)) && (c < 'a' || c > 'f')) return false;
  return true;
}

std::string lower_text(std::string text) {
  for (auto& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::optional<std::uint64_t> catalogue_size(const json& object, const std::string& where) {
  const auto& size = catalogue_field(object, "size_bytes", where);
  if (size.is_null()) return std::nullopt;
  if (!size.is_number_unsigned()) throw Error(where + ".size_bytes: must be a whole number of bytes or null");
  return size.get<std::uint64_t>();
}

CatalogueFile parse_catalogue_file(const json& item, const std::string& where) {
  if (!item.is_object()) throw Error(where + ": must be an object");
  CatalogueFile file;
  file.name = catalogue_string(item, "name", where);
  if (file.name.find_first_of("/\\") != std::string::npos || file.name == "." || file.name == "..")
    throw Error(where + ".name: \"" + file.name + "\" must be a plain file name");
  const auto& urls = catalogue_field(item, "urls", where);
  if (!urls.is_array() || urls.empty()) throw Error(where + ".urls: must be a non-empty array of strings");
  for (const auto& url : urls) {
    if (!url.is_string() || url.get<std::string>().empty()) throw Error(where + ".urls: must hold strings only");
    file.urls.push_back(url.get<std::string>());
  }
  file.size_bytes = catalogue_size(item, where);
  file.sha256 = catalogue_optional_string(item, "sha256", where);
  if (file.sha256 && !is_sha256_hex(*file.sha256))
    throw Error(where + ".sha256: must be 64 lower-case hex digits or null (unknown)");
  const auto& extract = catalogue_field(item, "extract", where);
  if (!extract.is_boolean()) throw Error(where + ".extract: must be true (an archive) or false (a plain file)");
  file.extract = extract.get<bool>();
  return file;
}

DatasetEntry parse_catalogue_entry(const json& item, const std::string& where) {
  if (!item.is_object()) throw Error(where + ": must be an object");
  DatasetEntry entry;
  entry.name = catalogue_string(item, "name", where);
  entry.description = catalogue_string(item, "description", where);
  entry.format = catalogue_string(item, "format", where);
  entry.access = catalogue_string(item, "access", where);
  if (entry.access != "direct" && entry.access != "share" && entry.access != "request" && entry.access != "login" &&
      entry.access != "script")
    throw Error(where + ".access: \"" + entry.access + "\" is not one of direct, share, request, login, script");
  const auto& urls = catalogue_field(item, "urls", where);
  if (!urls.is_array() || urls.empty()) throw Error(where + ".urls: must be a non-empty array of strings");
  for (const auto& url : urls) {
    if (!url.is_string() || url.get<std::string>().empty()) throw Error(where + ".urls: must hold strings only");
    entry.urls.push_back(url.get<std::string>());
  }
  const auto& size = catalogue_field(item, "size_bytes", where);
  if (!size.is_null()) {
    if (!size.is_number_unsigned()) throw Error(where + ".size_bytes: must be a whole number of bytes or null");
    entry.size_bytes = size.get<std::uint64_t>();
  }
  entry.licence = catalogue_optional_string(item, "licence", where);
  entry.sha256 = catalogue_optional_string(item, "sha256", where);
  if (entry.sha256 && !is_sha256_hex(*entry.sha256))
    throw Error(where + ".sha256: must be 64 lower-case hex digits or null (unknown)");
  if (item.contains("files")) {
    const auto& files = item.at("files");
    if (!files.is_array() || files.empty()) throw Error(where + ".files: must be a non-empty array of file objects");
    if (entry.access != "direct") throw Error(where + ".files: an entry of several files must have access \"direct\"");
    if (entry.size_bytes || entry.sha256)
      throw Error(where + ": an entry with \"files\" gives size_bytes and sha256 per file (null on the entry)");
    for (std::size_t i = 0; i < files.size(); ++i) {
      entry.files.push_back(parse_catalogue_file(files[i], where + ".files[" + std::to_string(i) + "]"));
      for (std::size_t j = 0; j < i; ++j)
        if (entry.files[j].name == entry.files[i].name)
          throw Error(where + ".files[" + std::to_string(i) + "].name: \"" + entry.files[i].name + "\" appears twice");
    }
  }
  return entry;
}

}  // namespace

std::vector<DatasetEntry> parse_catalogue(const std::string& json_text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw Error(source + ": not valid JSON (" + e.what() + ")");
  }
  if (!doc.is_object() || !doc.contains("datasets") || !doc.at("datasets").is_array())
    throw Error(source + ": missing field \"datasets\" (an array)");
  std::vector<DatasetEntry> entries;
  const auto& items = doc.at("datasets");
  for (std::size_t i = 0; i < items.size(); ++i) {
    auto entry = parse_catalogue_entry(items[i], source + ": datasets[" + std::to_string(i) + "]");
    for (const auto& other : entries)
      if (lower_text(other.name) == lower_text(entry.name))
        throw Error(source + ": datasets[" + std::to_string(i) + "].name: \"" + entry.name + "\" appears twice");
    entries.push_back(std::move(entry));
  }
  return entries;
}

const std::vector<DatasetEntry>& builtin_catalogue() {
  static const std::vector<DatasetEntry> entries = parse_catalogue(kDatasetsJson, "data/datasets.json");
  return entries;
}

std::vector<DatasetEntry> read_catalogue_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file + ": cannot open the catalogue file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_catalogue(text.str(), file);
}

bool DatasetEntry::checksums_known() const {
  if (files.empty()) return sha256.has_value();
  for (const auto& f : files)
    if (!f.sha256) return false;
  return true;
}

std::optional<std::uint64_t> DatasetEntry::total_size() const {
  if (files.empty()) return size_bytes;
  std::uint64_t total = 0;
  for (const auto& f : files) {
    if (!f.size_bytes) return std::nullopt;
    total += *f.size_bytes;
  }
  return total;
}

const DatasetEntry& find_dataset(const std::vector<DatasetEntry>& entries, const std::string& name) {
  std::string known;
  for (const auto& entry : entries) {
    if (lower_text(entry.name) == lower_text(name)) return entry;
    if (!known.empty()) known += ", ";
    known += entry.name;
  }
  std::string message = "dataset \"";
  message.append(name).append("\" is not in the catalogue (known: ").append(known).append(")");
  throw Error(message);
}

std::string size_text(const std::optional<std::uint64_t>& bytes) {
  if (!bytes) return "unknown";
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double value = static_cast<double>(*bytes);
  int unit = 0;
  while (value >= 1024 && unit < 4) {
    value /= 1024;
    ++unit;
  }
  char text[32];
  if (unit == 0)
    std::snprintf(text, sizeof text, "%llu B", static_cast<unsigned long long>(*bytes));
  else
    std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
  return text;
}

}  // namespace vprbench::catalogue
