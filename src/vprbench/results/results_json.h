#pragma once
// results.json (docs/results-format.md): the writer and, beside it, the reader of the run record. The keys
// of metrics come from the metric table (metric_table.h); every other key is spelled only in results_json.cc.
// JSON has no NaN or infinity: a non-finite number is written as null. A metric that is null reads back
// as undefined with its reason (from "undefined"); a null curve threshold reads back as NaN.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "vprbench/results/run_record.h"

namespace vprbench::results {

nlohmann::json to_json(const ResultsDocument& document);
nlohmann::json run_to_json(const RunRecord& run);

// Parses a results.json document. `source` names the file in error messages, which also give the JSON
// path of the problem ("runs[0].metrics.auc_pr: expected a number or null"). Throws vprbench::Error.
ResultsDocument results_from_json(const nlohmann::json& root, const std::string& source);

// Writes the document atomically (a reader never sees half a file).
void write_results_json(const std::filesystem::path& file, const ResultsDocument& document);
// Reads and parses a results.json file. Throws vprbench::Error naming the file and the problem.
ResultsDocument read_results_json(const std::filesystem::path& file);

}  // namespace vprbench::results
