#pragma once
// A results.json with made-up but realistic runs (curves that look like real ones, timings spread over
// orders of magnitude, some undefined metrics), for the report's tests and benchmark and for trying the
// report without running an evaluation. Nothing here is a measurement.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vprbench/results/run_record.h"

namespace vprbench::testing {

struct SyntheticOptions {
  int techniques = 10;
  // Each dataset: name, queries (= refs), true negatives among the queries.
  struct Dataset {
    std::string name;
    int queries = 100;
    int true_negatives = 0;
  };
  std::vector<Dataset> datasets{{"synthetic_corridor", 111, 0}, {"synthetic_tn", 200, 50}};
  std::uint32_t seed = 7;
};

// Technique names used: the ten of the paper (HOG, CoHOG, ...), then "Technique11", ...
std::vector<std::string> synthetic_technique_names(int count);

// The results document; with `csv_outdir`, each run's per-query CSV is written under it as well.
results::ResultsDocument synthetic_document(const SyntheticOptions& options, const std::string& dataset_root,
                                            const std::filesystem::path& csv_outdir = {});

// The results.json document. Each run names per_query/<dataset>/<technique>.csv; dataset paths are
// "synthetic_datasets/<name>" under `dataset_root` (not created here).
nlohmann::json synthetic_results(const SyntheticOptions& options = {},
                                 const std::string& dataset_root = "/nonexistent");

// Writes a complete OUTDIR: results.json, the per-query CSVs, and with `images` a small image dataset per
// dataset (OUTDIR/synthetic_datasets/<name>/{query,ref}/<i>.png) so the exemplar grid can be drawn.
void write_synthetic_outdir(const std::filesystem::path& outdir, const SyntheticOptions& options = {},
                            bool images = true);

}  // namespace vprbench::testing
