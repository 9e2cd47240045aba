#pragma once
// The run record: what one evaluation of one technique on one dataset produced, and the document that holds
// every run of an output folder. This is the one data model of results: the pipeline fills it, the
// writers of results/ serialise it, their readers give it back, and the report renders it.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "vprbench/core/timing.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/results/provenance.h"
#include "vprbench/results/statistics_record.h"
#include "vprbench/search/searcher.h"

namespace vprbench::results {

// The dataset as one run saw it.
struct DatasetFacts {
  std::string name;  // unique within the document
  std::string path;
  std::size_t queries = 0, refs = 0, true_negatives = 0;
  bool has_images = false;
  std::string ground_truth_file;
  std::size_t ground_truth_dropped_refs = 0;
  // Queries whose every ground-truth ref was out of range and dropped: they now count as true negatives.
  std::vector<std::size_t> ground_truth_emptied_queries;
};

struct TechniqueFacts {
  std::string name;  // unique within a dataset's runs
  std::string spec;  // every parameter, defaults included
};

// How each query's best refs were found (--search, docs/search.md). results.json writes it only for a Faiss
// search; a run without it was searched exactly.
using SearchRecord = SearchFacts;  // how the search was made (search/searcher.h)

struct RunRecord {
  DatasetFacts dataset;
  TechniqueFacts technique;
  std::string protocol;  // "standard" | "vprbench" (core/protocol.h), as written
  // Every metric value and curve. The per-query fields of Metrics (`correct`, the counts) are not part of
  // results.json; the per-query CSV carries them.
  Metrics metrics;
  TechniqueTiming timing;
  std::optional<DescriptorInfo> descriptor;
  std::string per_query_csv;  // relative to the output folder; empty when absent
  std::string scores_npy;     // relative to the output folder; empty unless --save-scores
  SearchRecord search;
  // Bootstrap intervals of the bootstrapped metrics (statistics_record.h); empty when statistics are off.
  MetricIntervals intervals;
  std::vector<std::string> notes;
};

// Where an evaluation stopped on a signal: the run in progress (empty when none had started, e.g. while
// loading) and the signal's name ("SIGINT", "SIGTERM"). Lets an incomplete results.json say what is missing.
struct Interruption {
  std::string dataset, technique, signal;
};

struct ResultsDocument : Provenance {
  bool complete = false;                    // false while runs are still being added, or when a run failed
  std::optional<Interruption> interrupted;  // set when a signal stopped the evaluation
  std::vector<RunRecord> runs;
  // Intervals' settings and the paired tests between techniques; absent when statistics are off (--bootstrap 0)
  // or not yet computed (they come after the last run, like PCU).
  std::optional<StatisticsRecord> statistics;

  // Names in order of first appearance in `runs` (the order the runs were made).
  std::vector<std::string> datasets() const;
  std::vector<std::string> techniques() const;
  // The run of `technique` on `dataset`, or nullptr when there is none.
  const RunRecord* find(const std::string& dataset, const std::string& technique) const;
  // The runs of one dataset, in run order.
  std::vector<const RunRecord*> runs_of(const std::string& dataset) const;
};

}  // namespace vprbench::results
