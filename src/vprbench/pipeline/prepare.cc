#include "vprbench/pipeline/prepare.h"

#include <cstdio>
#include <map>

#include "vprbench/core/error.h"
#include "vprbench/core/file_names.h"
#include "vprbench/technique/registry.h"

namespace vprbench::pipeline {

namespace {

// Gives each item its display name (unique in the run) and its file stem (unique after sanitising).
template <class Item>
void assign_names(std::vector<Item>& items, const std::vector<std::string>& raw_names) {
  const auto names = unique_display_names(raw_names);
  UniqueFileNames stems;
  for (std::size_t i = 0; i < items.size(); ++i) {
    items[i].name = names[i];
    items[i].file_stem = stems.claim(names[i]);
  }
}

}  // namespace

std::vector<PreparedTechnique> prepare_techniques(const PrepareOptions& options) {
  std::vector<PreparedTechnique> techniques;
  std::vector<std::string> raw_names;
  for (std::size_t i = 0; i < options.techniques.size(); ++i) {
    const std::string& spec = options.techniques[i];
    PreparedTechnique t;
    t.technique = options.technique_factory ? options.technique_factory(spec) : create_technique(spec);
    t.spec_as_given = spec;
    raw_names.push_back(options.technique_names.empty() ? t.technique->name() : options.technique_names[i]);
    techniques.push_back(std::move(t));
  }
  assign_names(techniques, raw_names);
  return techniques;
}

Prepared prepare(const PrepareOptions& options) {
  Prepared prepared;
  prepared.techniques = prepare_techniques(options);

  std::vector<std::string> raw_dataset_names;
  for (const auto& dir : options.datasets) {
    PreparedDataset p{load_dataset(dir, options.dataset_options), {}, {}};
    const Dataset& d = p.dataset;
    // A ground-truth-only dataset learns its map size from the first scores: evaluate_one warns then.
    const std::string warning = ground_truth_cleaning_warning(d.ground_truth_report, d.num_refs);
    if (!warning.empty() && d.num_refs != 0) std::fprintf(stderr, "vprbench: warning: %s\n", warning.c_str());
    if (!d.has_images())
      for (const auto& t : prepared.techniques)
        if (t.technique->needs_images())
          throw Error(d.root.string() + ": dataset has no query/ and ref/ images, which technique '" + t.spec_as_given +
                      "' needs (only precomputed techniques run on ground truth alone)");
    raw_dataset_names.push_back(d.name);
    prepared.datasets.push_back(std::move(p));
  }
  assign_names(prepared.datasets, raw_dataset_names);
  return prepared;
}

}  // namespace vprbench::pipeline
