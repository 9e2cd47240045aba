#pragma once
// The first stage of evaluate(): build every technique and load every dataset before any work is done, so
// that bad input fails at once; and give each a display name and a file stem that are unique in the run.
#include <memory>
#include <string>
#include <vector>

#include "vprbench/dataset/dataset.h"
#include "vprbench/pipeline/evaluate_options.h"
#include "vprbench/technique/technique.h"

namespace vprbench::pipeline {

struct PreparedTechnique {
  std::unique_ptr<Technique> technique;
  std::string spec_as_given;  // for error messages
  std::string name;           // unique in the run: "HOG", "HOG-2", ...
  std::string file_stem;      // unique after sanitising (core/file_names.h)
};

struct PreparedDataset {
  Dataset dataset;
  std::string name;
  std::string file_stem;
};

struct Prepared {
  std::vector<PreparedTechnique> techniques;
  std::vector<PreparedDataset> datasets;
};

// Throws vprbench::Error (one line naming the file or spec) on anything that cannot be evaluated.
Prepared prepare(const PrepareOptions& options);

// The techniques alone (what prepare() builds first), for commands whose inputs are not datasets (invariance).
std::vector<PreparedTechnique> prepare_techniques(const PrepareOptions& options);

}  // namespace vprbench::pipeline
