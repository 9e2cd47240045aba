#pragma once
// The whole Q x R score matrix of a technique, for tests that compare it with a reference matrix: the pipeline
// itself never makes one (it streams the technique's scorer through the search, docs/search.md).
#include <string>

#include "vprbench/dataset/dataset.h"
#include "vprbench/search/score_matrix.h"
#include "vprbench/technique/precomputed.h"
#include "vprbench/technique/technique.h"

namespace vprbench::testing {

// A technique's output with its scores made whole.
struct ScoredOutput : TechniqueOutput {
  ScoreMatrix scores;
};

// Scores one block of every query x every ref, adds the time it took to timing.match_wall_s, and gives t_m
// where the scorer measures it, as a search would.
ScoredOutput materialised(TechniqueOutput output);

// technique.evaluate(dataset, context), made whole.
ScoredOutput evaluate_whole(Technique& technique, const Dataset& dataset, const RunContext& context = {});

// load_precomputed(options, dataset_name), made whole.
ScoredOutput load_precomputed_whole(const PrecomputedOptions& options, const std::string& dataset_name);

}  // namespace vprbench::testing
