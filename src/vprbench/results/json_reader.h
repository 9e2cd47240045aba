#pragma once
// The strict reading vocabulary every reader of results/ shares (invariance.json, sweep.json, gt_sweep.json,
// timing.json, results.json's statistics): each accessor checks the type of one field and fails with one line
// "SOURCE: WHERE.KEY: what was expected", where WHERE is the JSON path of the parent ("" = the top level).
// A file's reader derives from it for what only that file has.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vprbench::results {

class StrictJsonReader {
 public:
  explicit StrictJsonReader(const std::string& source) : source(source) {}

  const std::string& source;  // the file, named in every error

  // The document's head: `root` is an object whose "format" is `format` and whose "version" is `version`.
  void expect_format(const nlohmann::json& root, const std::string& format, long long version) const;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const;
  static std::string key_path(const std::string& where, const std::string& key);
  static std::string indexed(const std::string& where, std::size_t i);

  // The field `key` of the object `parent`, of any type.
  const nlohmann::json& at(const nlohmann::json& parent, const std::string& key, const std::string& where) const;
  std::string string(const nlohmann::json& parent, const std::string& key, const std::string& where) const;
  // A string that must not be empty ("empty name").
  std::string name(const nlohmann::json& parent, const std::string& key, const std::string& where) const;
  bool boolean(const nlohmann::json& parent, const std::string& key, const std::string& where) const;
  // A number; null reads back as NaN (the writers' non-finite values).
  double number(const nlohmann::json& parent, const std::string& key, const std::string& where) const;
  double number_value(const nlohmann::json& v, const std::string& where) const;
  // A number; null = not known.
  std::optional<double> optional_number(const nlohmann::json& parent, const std::string& key,
                                        const std::string& where) const;
  std::size_t count(const nlohmann::json& parent, const std::string& key, const std::string& where) const;
  std::size_t count_value(const nlohmann::json& v, const std::string& where) const;
  // A count; null = not known.
  std::optional<std::size_t> optional_count(const nlohmann::json& parent, const std::string& key,
                                            const std::string& where) const;
  int integer(const nlohmann::json& parent, const std::string& key, const std::string& where) const;
  const nlohmann::json& object(const nlohmann::json& parent, const std::string& key, const std::string& where) const;
  const nlohmann::json& array(const nlohmann::json& parent, const std::string& key, const std::string& where) const;
  void expect_object(const nlohmann::json& v, const std::string& where) const;
  // An array of strings ("expected a string" at the first other element).
  std::vector<std::string> strings(const nlohmann::json& parent, const std::string& key,
                                   const std::string& where) const;
};

}  // namespace vprbench::results
