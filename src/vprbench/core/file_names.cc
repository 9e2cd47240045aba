#include "vprbench/core/file_names.h"

#include <cctype>
#include <map>

namespace vprbench {

std::string file_safe_name(const std::string& name) {
  std::string out;
  for (const char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return out.empty() ? "unnamed" : out;
}

std::string UniqueFileNames::claim(const std::string& name) {
  const std::string base = file_safe_name(name);
  std::string unique = base;
  for (int i = 2; used_.count(unique); ++i) unique = base + "_" + std::to_string(i);
  used_.insert(unique);
  return unique;
}

std::vector<std::string> unique_display_names(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  std::map<std::string, int> seen;
  for (const auto& name : names) {
    const int n = ++seen[name];
    out.push_back(n == 1 ? name : name + "-" + std::to_string(n));
  }
  return out;
}

}  // namespace vprbench
