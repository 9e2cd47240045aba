#include "vprbench/technique/spec.h"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "vprbench/core/error.h"

namespace vprbench {

TechniqueSpec parse_technique_spec(const std::string& text) {
  TechniqueSpec spec;
  spec.text = text;
  const auto colon = text.find(':');
  spec.name = text.substr(0, colon);
  if (spec.name.empty()) throw Error("technique spec '" + text + "': empty technique name");
  if (colon == std::string::npos) return spec;
  spec.argument = text.substr(colon + 1);
  if (spec.name == "precomputed") return spec;  // the argument is a path, possibly with ',' or '='
  std::stringstream pairs(spec.argument);
  std::string pair;
  while (std::getline(pairs, pair, ',')) {
    if (pair.empty()) continue;
    const auto eq = pair.find('=');
    if (eq == std::string::npos || eq == 0)
      throw Error("technique spec '" + text + "': expected key=value, got '" + pair + "'");
    const std::string key = pair.substr(0, eq);
    if (spec.params.count(key)) throw Error("technique spec '" + text + "': parameter '" + key + "' given twice");
    spec.params[key] = pair.substr(eq + 1);
  }
  return spec;
}

SpecParams::SpecParams(std::string technique, std::map<std::string, std::string> params)
    : technique_(std::move(technique)), given_(std::move(params)) {}

std::string SpecParams::get_string(const std::string& key, const std::string& fallback, const std::string& help) {
  known_.push_back({key, fallback, help});
  const auto it = given_.find(key);
  const std::string value = it == given_.end() ? fallback : it->second;
  used_.emplace_back(key, value);
  return value;
}

int SpecParams::get_int(const std::string& key, int fallback, const std::string& help) {
  const std::string text = get_string(key, std::to_string(fallback), help);
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size())
    throw Error(technique_ + ": parameter '" + key + "' must be an integer, got '" + text + "'");
  return value;
}

double SpecParams::get_double(const std::string& key, double fallback, const std::string& help) {
  std::ostringstream fallback_text;
  fallback_text << fallback;
  const std::string text = get_string(key, fallback_text.str(), help);
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw Error(technique_ + ": parameter '" + key + "' must be a number, got '" + text + "'");
}

bool SpecParams::get_bool(const std::string& key, bool fallback, const std::string& help) {
  const std::string text = get_string(key, fallback ? "true" : "false", help);
  if (text == "true" || text == "1" || text == "yes") return true;
  if (text == "false" || text == "0" || text == "no") return false;
  throw Error(technique_ + ": parameter '" + key + "' must be true or false, got '" + text + "'");
}

void SpecParams::reject_unknown() const {
  for (const auto& [key, value] : given_) {
    const bool asked =
        std::any_of(known_.begin(), known_.end(), [&name = key](const Known& k) { return k.key == name; });
    if (asked) continue;
    std::string names;
    for (const auto& k : known_) names += (names.empty() ? "" : ", ") + k.key;
    throw Error(technique_ + ": unknown parameter '" + key + "' (known: " + (names.empty() ? "none" : names) + ")");
  }
}

std::string SpecParams::canonical_spec() const {
  std::string out = technique_;
  for (std::size_t i = 0; i < used_.size(); ++i) out += (i == 0 ? ":" : ",") + used_[i].first + "=" + used_[i].second;
  return out;
}

}  // namespace vprbench
