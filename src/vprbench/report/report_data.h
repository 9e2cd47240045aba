#pragma once
// What the report needs from OUTDIR/results.json (docs/results-format.md), read once and checked, so that the
// figures and tables work on typed values and a malformed file gets one clear error line.
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vprbench::report {

// A value that may be missing; when missing, `reason` says why (shown as the table cell's tooltip).
struct MaybeValue {
  std::optional<double> value;
  std::string reason;
};

struct XYCurve {
  std::vector<double> x, y;
};

struct RunData {
  // dataset
  std::string dataset, dataset_path, ground_truth_file;
  std::size_t queries = 0, refs = 0, true_negatives = 0, ground_truth_dropped_refs = 0;
  // technique
  std::string technique, spec, protocol;
  // metrics, keyed as in results.json ("auc_pr", "auc_roc", "extended_precision", ...)
  std::map<std::string, MaybeValue> metrics;
  std::map<int, MaybeValue> recall_at_n;
  // timing (seconds) and descriptor size (bytes)
  MaybeValue encode_s, match_s, descriptor_bytes;
  std::string timing_source, descriptor_dtype;
  std::optional<double> descriptor_dims;
  // curves
  XYCurve pr;                  // x = recall, y = precision
  std::optional<XYCurve> roc;  // x = FPR, y = TPR; absent when undefined
  std::map<int, int> tp_gap_histogram;
  std::string per_query_csv;   // relative to OUTDIR; empty when absent
  std::vector<std::string> notes;

  // The metric by key, or a missing value whose reason says the key was absent.
  MaybeValue metric(const std::string& key) const;
};

struct ReportData {
  std::string version, created_utc, command, protocol;
  nlohmann::json machine;  // free-form object, shown as key: value lines
  std::vector<RunData> runs;

  // Names in order of first appearance in `runs` (the order eval ran them).
  std::vector<std::string> datasets() const;
  std::vector<std::string> techniques() const;
  // The run of `technique` on `dataset`, or nullptr when it was not run.
  const RunData* find(const std::string& dataset, const std::string& technique) const;
  // The runs of one dataset, in run order.
  std::vector<const RunData*> runs_of(const std::string& dataset) const;
};

// Parses a results.json document. `source` names the file in error messages.
ReportData parse_report_data(const nlohmann::json& root, const std::string& source);
// Reads and parses OUTDIR/results.json. Throws vprbench::Error naming the file and the problem.
ReportData load_report_data(const std::filesystem::path& results_json);

}  // namespace vprbench::report
