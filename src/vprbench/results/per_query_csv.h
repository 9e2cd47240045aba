#pragma once
// OUTDIR/per_query/<dataset>/<technique>.csv (docs/results-format.md): one line per query,
//   query,top1_ref,score,correct,ground_truth
// ground_truth is the space-separated refs (empty for a true negative); score is "nan" when the query had
// no finite score. The writer and its reader live together.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/search/query_ranking.h"

namespace vprbench::results {

struct PerQueryRow {
  std::size_t query = 0;
  int top1_ref = -1;  // -1: no answer
  double score = 0;   // NaN when the query had no finite score
  bool correct = false;
  std::vector<int> ground_truth;  // empty = a true negative (no match in the map)
};

std::vector<PerQueryRow> per_query_rows(const std::vector<QueryRanking>& rankings, const GroundTruth& gt);

void write_per_query_csv(const std::filesystem::path& file, const std::vector<PerQueryRow>& rows);
// Throws vprbench::Error naming the file and the line on anything malformed.
std::vector<PerQueryRow> read_per_query_csv(const std::filesystem::path& file);

}  // namespace vprbench::results
