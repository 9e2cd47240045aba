#pragma once
// OUTDIR/summary.csv: tidy, one row per dataset x technique, with every scalar metric of the metric table as
// a column (the stored metrics, RecallRate@N for every N of the runs, t_e, t_m, descriptor bytes), so that
// pandas.read_csv gives a table to group and pivot; with statistics, then `<key>_lower` and `<key>_upper` for
// each bootstrap interval (run.intervals). An empty cell is an undefined value. The writer and its
// reader live together.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/results/run_record.h"

namespace vprbench::results {

struct SummaryRow {
  std::string dataset, technique, protocol;
  std::map<std::string, std::optional<double>> values;  // by column key
};

struct Summary {
  std::vector<std::string> value_columns;  // column keys after dataset,technique,protocol, in order
  std::vector<SummaryRow> rows;
};

Summary summary_of(const ResultsDocument& document);
void write_summary_csv(const std::filesystem::path& file, const Summary& summary);
// Throws vprbench::Error naming the file and the line on anything malformed.
Summary read_summary_csv(const std::filesystem::path& file);

}  // namespace vprbench::results
