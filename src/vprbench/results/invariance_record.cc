#include "vprbench/results/invariance_record.h"

#include <algorithm>

namespace vprbench::results {

const InvarianceAxisResult* InvarianceRun::find_axis(const std::string& name) const {
  for (const auto& a : axes)
    if (a.axis == name) return &a;
  return nullptr;
}

const InvarianceRun* InvarianceDocument::find(const std::string& set, const std::string& technique) const {
  for (const auto& run : runs)
    if (run.set == set && run.technique.name == technique) return &run;
  return nullptr;
}

std::vector<std::string> InvarianceDocument::techniques() const {
  std::vector<std::string> names;
  for (const auto& run : runs)
    if (std::find(names.begin(), names.end(), run.technique.name) == names.end()) names.push_back(run.technique.name);
  return names;
}

}  // namespace vprbench::results
