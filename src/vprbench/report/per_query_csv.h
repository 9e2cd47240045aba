#pragma once
#include <filesystem>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/search/query_ranking.h"

namespace vprbench {

// OUTDIR/per_query/<dataset>/<technique>.csv: query,top1_ref,score,correct,ground_truth
// (ground_truth: space-separated refs, empty for a true negative; score "nan" for a row without numbers).
void write_per_query_csv(const std::filesystem::path& file, const std::vector<QueryRanking>& rankings,
                         const GroundTruth& gt);

}  // namespace vprbench
