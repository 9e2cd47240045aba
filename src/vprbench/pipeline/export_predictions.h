#pragma once
// `vprbench export-predictions OUTDIR --technique NAME --to vpr-methods|pairs --out PATH`: the top-K refs per
// query of one run of an evaluation (its per-query CSV, results/per_query_csv.h), named by their images (the
// dataset is reloaded from the path results.json records), for the tools the field feeds predictions to:
// - vpr-methods: PATH/preds/<q>.txt as VPR-methods-evaluation's --num_preds_to_save writes them (query path,
//   predictions paths, positives paths), with PATH/export_predictions.json saying how they were made;
// - pairs: PATH, hloc's retrieval pairs, one "query_name ref_name" line per prediction, names relative to the
//   dataset root, with PATH.json beside it saying how it was made.
#include <cstddef>
#include <filesystem>
#include <string>

#include "vprbench/dataset/dataset.h"

namespace vprbench::pipeline {

struct ExportPredictionsOptions {
  std::filesystem::path outdir;  // an eval's output folder (results.json, per_query/)
  std::string dataset;           // empty = the only dataset the technique ran on
  std::string technique;
  std::size_t top_k = 0;  // 0 = every ref the per-query CSV kept
  std::string to;         // "vpr-methods" or "pairs"
  std::filesystem::path out;
  bool force = false;       // replace an existing PATH
  DatasetLoadOptions load;  // how the dataset folder is read again (--format and the other dataset flags)
  std::string command;      // for the provenance
};

struct ExportPredictionsSummary {
  std::string dataset, technique;
  std::size_t queries = 0, top_k = 0, predictions = 0;
  std::filesystem::path out;
};

// Throws vprbench::Error (one line) on an unknown technique, dataset or --to, a run without a per-query CSV,
// a --top-k beyond what the CSV kept, a dataset that no longer matches the run or has no images, or an
// existing PATH without --force.
ExportPredictionsSummary export_predictions(const ExportPredictionsOptions& options);

}  // namespace vprbench::pipeline
