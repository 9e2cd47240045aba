#include "vprbench/results/json_reader.h"

#include <cmath>

#include "vprbench/core/error.h"

namespace vprbench::results {

using nlohmann::json;

void StrictJsonReader::fail(const std::string& where, const std::string& what) const {
  throw Error(source + ": " + where + ": " + what);
}

void StrictJsonReader::expect_format(const json& root, const std::string& format, long long version) const {
  if (!root.is_object()) fail("top level", "expected a JSON object");
  const std::string found = string(root, "format", "");
  if (found != format) fail("format", "\"" + found + "\" is not \"" + format + "\"");
  const json& v = at(root, "version", "");
  if (!v.is_number_integer()) fail("version", "expected an integer");
  if (v.get<long long>() != version)
    fail("version", std::to_string(v.get<long long>()) + " is not a version this vprbench reads (" +
                        std::to_string(version) + ")");
}

std::string StrictJsonReader::key_path(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

std::string StrictJsonReader::indexed(const std::string& where, std::size_t i) {
  return where + "[" + std::to_string(i) + "]";
}

const json& StrictJsonReader::at(const json& parent, const std::string& key, const std::string& where) const {
  if (!parent.is_object()) fail(where.empty() ? "top level" : where, "expected an object");
  if (!parent.contains(key)) fail(where.empty() ? "top level" : where, "missing \"" + key + "\"");
  return parent.at(key);
}

std::string StrictJsonReader::string(const json& parent, const std::string& key, const std::string& where) const {
  const json& v = at(parent, key, where);
  if (!v.is_string()) fail(key_path(where, key), "expected a string");
  return v.get<std::string>();
}

std::string StrictJsonReader::name(const json& parent, const std::string& key, const std::string& where) const {
  std::string s = string(parent, key, where);
  if (s.empty()) fail(key_path(where, key), "empty name");
  return s;
}

bool StrictJsonReader::boolean(const json& parent, const std::string& key, const std::string& where) const {
  const json& v = at(parent, key, where);
  if (!v.is_boolean()) fail(key_path(where, key), "expected true or false");
  return v.get<bool>();
}

double StrictJsonReader::number_value(const json& v, const std::string& where) const {
  if (v.is_null()) return std::nan("");
  if (!v.is_number()) fail(where, "expected a number or null");
  return v.get<double>();
}

double StrictJsonReader::number(const json& parent, const std::string& key, const std::string& where) const {
  return number_value(at(parent, key, where), key_path(where, key));
}

std::optional<double> StrictJsonReader::optional_number(const json& parent, const std::string& key,
                                                        const std::string& where) const {
  const json& v = at(parent, key, where);
  if (v.is_null()) return std::nullopt;
  if (!v.is_number()) fail(key_path(where, key), "expected a number or null");
  return v.get<double>();
}

std::size_t StrictJsonReader::count_value(const json& v, const std::string& where) const {
  if (!v.is_number_integer() || v.get<long long>() < 0) fail(where, "expected a non-negative integer");
  return static_cast<std::size_t>(v.get<long long>());
}

std::size_t StrictJsonReader::count(const json& parent, const std::string& key, const std::string& where) const {
  return count_value(at(parent, key, where), key_path(where, key));
}

std::optional<std::size_t> StrictJsonReader::optional_count(const json& parent, const std::string& key,
                                                            const std::string& where) const {
  const json& v = at(parent, key, where);
  if (v.is_null()) return std::nullopt;
  if (!v.is_number_integer() || v.get<long long>() < 0)
    fail(key_path(where, key), "expected a non-negative integer or null");
  return static_cast<std::size_t>(v.get<long long>());
}

int StrictJsonReader::integer(const json& parent, const std::string& key, const std::string& where) const {
  const json& v = at(parent, key, where);
  if (!v.is_number_integer()) fail(key_path(where, key), "expected an integer");
  return v.get<int>();
}

const json& StrictJsonReader::object(const json& parent, const std::string& key, const std::string& where) const {
  const json& v = at(parent, key, where);
  if (!v.is_object()) fail(key_path(where, key), "expected an object");
  return v;
}

const json& StrictJsonReader::array(const json& parent, const std::string& key, const std::string& where) const {
  const json& v = at(parent, key, where);
  if (!v.is_array()) fail(key_path(where, key), "expected an array");
  return v;
}

void StrictJsonReader::expect_object(const json& v, const std::string& where) const {
  if (!v.is_object()) fail(where, "expected an object");
}

std::vector<std::string> StrictJsonReader::strings(const json& parent, const std::string& key,
                                                   const std::string& where) const {
  const json& v = array(parent, key, where);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string()) fail(indexed(key_path(where, key), i), "expected a string");
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

}  // namespace vprbench::results
