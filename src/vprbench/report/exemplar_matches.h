#pragma once
// The exemplar-matches figure (the paper's qualitative figure): for a few queries of one dataset, the query
// image, the image each technique retrieved (framed green when correct, red when wrong) and a ground-truth
// reference image, composed into one PNG grid with OpenCV. Needs the per-query CSVs that results.json names
// and the dataset's images; without them there is nothing to draw.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/results/run_record.h"

namespace vprbench::report {

struct ExemplarOptions {
  std::vector<int> queries;  // query indices to show; empty = `count` queries spread evenly over the dataset
  int count = 4;
  int tile_height = 120;  // pixels of each image in the grid
};

struct ExemplarResult {
  std::optional<std::filesystem::path> png;  // written grid, when it could be drawn
  std::vector<int> queries;                  // the queries shown
  std::string note;                          // why nothing (or less) was drawn; empty when all is well
};

// Reads OUTDIR/<per_query_csv> of each run of `dataset` and the images under the dataset's path, and writes
// the grid to `png` (atomically). Missing CSVs or images are not errors: the result says what was missing.
// A per-query CSV that exists but is malformed throws vprbench::Error naming it.
ExemplarResult write_exemplar_grid(const results::ResultsDocument& data, const std::string& dataset,
                                   const std::filesystem::path& outdir, const std::filesystem::path& png,
                                   const ExemplarOptions& options);

}  // namespace vprbench::report
