#pragma once
// `vprbench compare-search OUTDIR...`: evaluations of one technique on one dataset that differ only in --search,
// read from their results.json and set against the exact one (analysis/search_comparison.h): Recall@N lost and
// search time gained, as a console table and, where asked, a CSV.
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/analysis/search_comparison.h"

namespace vprbench::pipeline {

struct CompareSearchRequest {
  std::vector<std::filesystem::path> outdirs;
  std::string dataset, technique;  // empty = the folder's only one (an error when it holds several)
  std::filesystem::path csv;       // empty = no CSV
  std::vector<int> recall_at;      // the N compared (empty = all that every run reports)
};

// Throws vprbench::Error naming the folder when its results.json is missing or malformed, or the dataset or
// technique is ambiguous or absent; and as compare_search_runs does.
analysis::SearchComparison compare_search(const CompareSearchRequest& request);

// The console text: what was compared, then one row per backend.
std::string compare_search_text(const analysis::SearchComparison& comparison);

// One row per backend: folder, search, R@N and R@N lost per N, search_s, train_s, add_s, query_s, speedups.
void write_compare_search_csv(const std::filesystem::path& file, const analysis::SearchComparison& comparison);

}  // namespace vprbench::pipeline
