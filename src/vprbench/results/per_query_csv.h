#pragma once
// OUTDIR/per_query/<dataset>/<technique>.csv (docs/results-format.md): one line per query,
//   query,top1_ref,score,correct,ground_truth,top_refs,top_scores,ground_truth_ranks
// ground_truth is the space-separated refs (empty for a true negative); score is "nan" when the query had
// no finite score; top_refs and top_scores are the K best refs and their scores, best first, space-separated
// (the predictions retrieval code saves); ground_truth_ranks is the 0-based rank of each ground-truth ref in
// the query's full score row, ascending (what RecallRate@N and mAP need, so that the statistics can recompute
// them from this file alone). The writer and its reader live together; the reader also takes files of the
// first five or seven columns only (older files: no ranks).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/search/query_ranking.h"

namespace vprbench::results {

struct PerQueryRow {
  std::size_t query = 0;
  int top1_ref = -1;  // -1: no answer
  double score = 0;   // NaN when the query had no finite score
  bool correct = false;
  std::vector<int> ground_truth;   // empty = a true negative (no match in the map)
  std::vector<int> top_refs;       // the K best refs, best first
  std::vector<double> top_scores;  // their scores
  // Ranks of the ground-truth refs, ascending; absent in files written before the column existed.
  std::optional<std::vector<std::size_t>> ground_truth_ranks;
};

// One row per query, keeping at most `top_k` of each ranking's best refs.
std::vector<PerQueryRow> per_query_rows(const std::vector<QueryRanking>& rankings, const GroundTruth& gt,
                                        std::size_t top_k);

void write_per_query_csv(const std::filesystem::path& file, const std::vector<PerQueryRow>& rows);
// Throws vprbench::Error naming the file and the line on anything malformed.
std::vector<PerQueryRow> read_per_query_csv(const std::filesystem::path& file);

}  // namespace vprbench::results
