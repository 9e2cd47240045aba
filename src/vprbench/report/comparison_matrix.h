#pragma once
// The report's paired tests (results.json "statistics"; docs/metrics.md, "Statistics"): per dataset, a matrix of
// techniques for the AUC-PR difference (row minus column, paired bootstrap over the same queries) and one for
// McNemar's exact test on top-1 correctness, both with Holm-adjusted p-values over the dataset's pairs.
#include <string>

#include "vprbench/results/run_record.h"

namespace vprbench::report {

// "" when the document has no statistics for `dataset`. `id` anchors the first table.
std::string comparison_matrices_html(const results::ResultsDocument& data, const std::string& dataset,
                                     const std::string& id);

// The paragraph that explains the matrices and the leaderboard's significance marks, once.
std::string comparison_explanation_html(const results::StatisticsRecord& statistics);

}  // namespace vprbench::report
