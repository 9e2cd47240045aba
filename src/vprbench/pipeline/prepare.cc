#include "vprbench/pipeline/prepare.h"

#include <cstdio>
#include <map>

#include "vprbench/core/error.h"
#include "vprbench/core/file_names.h"
#include "vprbench/technique/registry.h"

namespace vprbench::pipeline {

namespace {

// Gives each entry a name unique within the run ("HOG", "HOG-2", ...).
std::vector<std::string> unique_names(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  std::map<std::string, int> seen;
  for (const auto& name : names) {
    const int n = ++seen[name];
    out.push_back(n == 1 ? name : name + "-" + std::to_string(n));
  }
  return out;
}

}  // namespace

Prepared prepare(const EvaluateOptions& options) {
  options.check();
  Prepared prepared;
  std::vector<std::string> raw_names;
  for (const auto& spec : options.techniques) {
    PreparedTechnique t;
    t.technique = create_technique(spec);
    t.spec_as_given = spec;
    raw_names.push_back(t.technique->name());
    prepared.techniques.push_back(std::move(t));
  }
  const auto technique_names = unique_names(raw_names);
  UniqueFileNames technique_stems;
  for (std::size_t i = 0; i < prepared.techniques.size(); ++i) {
    prepared.techniques[i].name = technique_names[i];
    prepared.techniques[i].file_stem = technique_stems.claim(technique_names[i]);
  }

  std::vector<std::string> raw_dataset_names;
  for (const auto& dir : options.datasets) {
    PreparedDataset p{load_dataset(dir), {}, {}};
    const Dataset& d = p.dataset;
    if (d.ground_truth_report.dropped_out_of_range)
      std::fprintf(stderr, "vprbench: warning: %s: dropped %zu ground-truth ref indices outside 0..%zu\n",
                   d.ground_truth_report.file.c_str(), d.ground_truth_report.dropped_out_of_range, d.num_refs - 1);
    if (!d.has_images())
      for (const auto& t : prepared.techniques)
        if (t.technique->needs_images())
          throw Error(d.root.string() + ": dataset has no query/ and ref/ images, which technique '" + t.spec_as_given +
                      "' needs (only precomputed techniques run on ground truth alone)");
    raw_dataset_names.push_back(d.name);
    prepared.datasets.push_back(std::move(p));
  }
  const auto dataset_names = unique_names(raw_dataset_names);
  UniqueFileNames dataset_stems;
  for (std::size_t i = 0; i < prepared.datasets.size(); ++i) {
    prepared.datasets[i].name = dataset_names[i];
    prepared.datasets[i].file_stem = dataset_stems.claim(dataset_names[i]);
  }
  return prepared;
}

}  // namespace vprbench::pipeline
