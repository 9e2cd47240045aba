#pragma once
// `vprbench compare-search`: the same technique on the same dataset searched by several backends (--search, docs
// /search.md), each an eval of its own, set against the exact search: the Recall@N each backend loses and the
// search time it gains. Pure: the runs come in, already read from their results.json.
#include <optional>
#include <string>
#include <vector>

#include "vprbench/results/run_record.h"

namespace vprbench::analysis {

struct SearchRun {
  std::string folder;  // where its results.json was read, for the table and errors
  const results::RunRecord* run = nullptr;
};

struct SearchComparisonRow {
  std::string folder, search;                      // search: "exact" or "faiss:FACTORY;key=value"
  std::vector<std::optional<double>> recall;       // per SearchComparison::recall_at; empty when the run lacks it
  std::vector<std::optional<double>> recall_lost;  // exact's minus this one's (0 for the exact row)
  std::optional<double> search_s;                 // the whole search: exact's streamed search, Faiss's train+add+search
  std::optional<double> train_s, add_s, query_s;  // Faiss's phases (query_s: the search call alone)
  std::optional<double> speedup;                  // exact's search_s / this search_s
  std::optional<double> speedup_queries_only;     // exact's search_s / query_s: with the index already built
};

struct SearchComparison {
  std::string dataset, technique, spec;
  std::size_t queries = 0;
  std::vector<int> recall_at;  // the N that every run has
  std::size_t baseline = 0;    // the exact row
  std::vector<SearchComparisonRow> rows;
};

// `recall_at`: the N to compare (empty = every N that all runs report); N that some run lacks are left out.
// Throws vprbench::Error in one line when fewer than two runs are given, none was searched exactly, the runs
// differ in dataset, query count, technique spec or protocol (their differences would not be the search's), or
// no asked N is in every run.
SearchComparison compare_search_runs(const std::vector<SearchRun>& runs, const std::vector<int>& recall_at = {});

}  // namespace vprbench::analysis
