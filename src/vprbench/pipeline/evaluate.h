#pragma once
// `vprbench eval`: prepare (prepare.h) -> evaluate one dataset x technique at a time (evaluate_one.h) ->
// record it in the output folder (results.json after every run, per-query CSVs, scores), then the
// cross-technique PCU, summary.csv and the report.
#include <cstddef>
#include <filesystem>

#include "vprbench/pipeline/evaluate_options.h"

namespace vprbench {

struct EvaluateSummary {
  std::filesystem::path results_json;
  std::size_t runs = 0;
};

// Throws vprbench::Error on bad input, before writing anything when the problem is found while preparing;
// results of runs already finished are kept on disk (results.json with "complete": false).
EvaluateSummary evaluate(const EvaluateOptions& options);

}  // namespace vprbench
