#include "vprbench/results/invariance_record.h"

#include <algorithm>

namespace vprbench::results {

const InvarianceRun* InvarianceDocument::find(const std::string& set, const std::string& technique) const {
  for (const auto& run : runs)
    if (run.set == set && run.technique.name == technique) return &run;
  return nullptr;
}

std::vector<std::string> InvarianceDocument::techniques() const {
  std::vector<std::string> out;
  for (const auto& run : runs)
    if (std::find(out.begin(), out.end(), run.technique.name) == out.end()) out.push_back(run.technique.name);
  return out;
}

}  // namespace vprbench::results
