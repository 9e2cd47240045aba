#pragma once
// The second stage of evaluate(): one technique on one dataset -> scores -> per-query rankings -> metrics.
#include <string>
#include <vector>

#include "vprbench/dataset/dataset.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/results/run_record.h"
#include "vprbench/search/query_ranking.h"
#include "vprbench/search/score_matrix.h"
#include "vprbench/technique/technique.h"

namespace vprbench::pipeline {

struct EvaluatedRun {
  results::RunRecord record;  // everything but the names and the output paths, which the caller gives
  std::vector<QueryRanking> rankings;
  ScoreMatrix scores;
};

// How many top references each query keeps: the largest RecallRate@N asked for (or the protocol's default).
std::size_t ranking_depth(const MetricsOptions& options);

// Runs `technique` on `dataset`, keeping the `depth` best refs of each query (at least the largest
// RecallRate@N). A dataset with ground truth alone takes its map size from the scores and is reloaded
// against it. Throws vprbench::Error when the scores' size does not match the dataset.
EvaluatedRun evaluate_one(Dataset& dataset, Technique& technique, const std::string& spec_as_given,
                          const RunContext& context, const MetricsOptions& metrics, std::size_t depth);

results::DatasetFacts facts_of(const Dataset& dataset);

}  // namespace vprbench::pipeline
