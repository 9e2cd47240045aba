#include "vprbench/results/run_record.h"

#include <algorithm>

namespace vprbench::results {

namespace {
template <class Field>
std::vector<std::string> names_in_order(const std::vector<RunRecord>& runs, Field field) {
  std::vector<std::string> out;
  for (const auto& run : runs)
    if (std::find(out.begin(), out.end(), field(run)) == out.end()) out.push_back(field(run));
  return out;
}
}  // namespace

std::vector<std::string> ResultsDocument::datasets() const {
  return names_in_order(runs, [](const RunRecord& r) { return r.dataset.name; });
}

std::vector<std::string> ResultsDocument::techniques() const {
  return names_in_order(runs, [](const RunRecord& r) { return r.technique.name; });
}

const RunRecord* ResultsDocument::find(const std::string& dataset, const std::string& technique) const {
  for (const auto& run : runs)
    if (run.dataset.name == dataset && run.technique.name == technique) return &run;
  return nullptr;
}

std::vector<const RunRecord*> ResultsDocument::runs_of(const std::string& dataset) const {
  std::vector<const RunRecord*> out;
  for (const auto& run : runs)
    if (run.dataset.name == dataset) out.push_back(&run);
  return out;
}

}  // namespace vprbench::results
