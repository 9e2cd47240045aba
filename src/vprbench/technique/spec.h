#pragma once
#include <map>
#include <string>
#include <vector>

namespace vprbench {

// A technique spec string: `name` or `name:key=value,key=value`. For `precomputed:PATH` the part after
// the colon is a path (kept whole in `argument`), not key=value pairs. Values may not contain ','.
struct TechniqueSpec {
  std::string name;
  std::string argument;                       // text after the first ':' (unparsed)
  std::map<std::string, std::string> params;  // parsed key=value pairs (empty when argument is a path)
  std::string text;                           // the spec as given
};

// Parses `name:key=value,...`. Throws vprbench::Error naming the spec on a malformed pair.
TechniqueSpec parse_technique_spec(const std::string& text);

// Typed access to spec parameters with defaults; every key read is recorded so that unknown keys can be
// reported ("hog: unknown parameter 'cel' (known: cell, block, ...)") and the full spec rebuilt.
class SpecParams {
 public:
  SpecParams(std::string technique, std::map<std::string, std::string> params);
  int get_int(const std::string& key, int fallback, const std::string& help);
  double get_double(const std::string& key, double fallback, const std::string& help);
  std::string get_string(const std::string& key, const std::string& fallback, const std::string& help);
  bool get_bool(const std::string& key, bool fallback, const std::string& help);
  // Whether the spec gave `key` (rather than leaving it to its default).
  bool given(const std::string& key) const { return given_.count(key) != 0; }
  // Throws vprbench::Error if a parameter was given that no get_* asked for.
  void reject_unknown() const;
  // `name:key=value,...` with every parameter asked for, in the order asked, defaults included.
  std::string canonical_spec() const;

  struct Known {
    std::string key, default_value, help;
  };
  const std::vector<Known>& known() const { return known_; }

 private:
  std::string technique_;
  std::map<std::string, std::string> given_;
  std::vector<Known> known_;
  std::vector<std::pair<std::string, std::string>> used_;  // key, value as used
};

}  // namespace vprbench
