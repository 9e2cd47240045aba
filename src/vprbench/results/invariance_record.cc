// TEMPORARY (issue 10, report helper): only so this branch links; another helper writes the real
// invariance_record.cc. Keep theirs at merge.
#include "vprbench/results/invariance_record.h"

#include <algorithm>

namespace vprbench::results {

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
