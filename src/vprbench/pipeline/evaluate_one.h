#pragma once
// The second stage of evaluate(): one technique on one dataset -> scores -> per-query rankings -> metrics.
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/dataset/dataset.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/results/run_record.h"
#include "vprbench/search/query_ranking.h"
#include "vprbench/search/score_matrix.h"
#include "vprbench/search/search_backend.h"
#include "vprbench/technique/technique.h"

namespace vprbench::pipeline {

struct EvaluatedRun {
  results::RunRecord record;  // everything but the names and the output paths, which the caller gives
  std::vector<QueryRanking> rankings;
  ScoreMatrix scores;  // the full matrix only with EvaluateOneOptions::keep_scores (else empty)
};

// What evaluate_one keeps besides the rankings (docs/search.md): by default nothing of size Q x R.
struct EvaluateOneOptions {
  bool keep_scores = false;               // EvaluatedRun::scores holds the full matrix (the gt-sweep needs it)
  std::filesystem::path save_scores_npy;  // non-empty: every score block goes into this float32 .npy (mmap)
  SearchBackend search;                   // exact, or a Faiss index (dense-descriptor techniques only)
};

// How many top references each query keeps: the largest RecallRate@N asked for (or the protocol's default).
std::size_t ranking_depth(const MetricsOptions& options);

// Runs `technique` on `dataset`, keeping the `depth` best refs of each query (at least the largest
// RecallRate@N). A dataset with ground truth alone takes its map size from the scores and is reloaded
// against it. Throws vprbench::Error when the scores' size does not match the dataset.
// The scores are streamed in blocks (search/stream_search.h) unless the technique gave a whole matrix.
EvaluatedRun evaluate_one(Dataset& dataset, Technique& technique, const std::string& spec_as_given,
                          const RunContext& context, const MetricsOptions& metrics, std::size_t depth,
                          const EvaluateOneOptions& options = {});

results::DatasetFacts facts_of(const Dataset& dataset);

}  // namespace vprbench::pipeline
