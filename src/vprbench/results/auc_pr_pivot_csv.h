#pragma once
// OUTDIR/summary_auc_pr.csv: the paper's table, AUC-PR of every technique (columns) on every dataset (rows); an
// empty cell is an undefined AUC-PR or a run that was not made. The writer and its reader live together.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/results/run_record.h"

namespace vprbench::results {

struct AucPrPivot {
  std::vector<std::string> techniques;                     // column order
  std::vector<std::string> datasets;                       // row order
  std::vector<std::vector<std::optional<double>>> auc_pr;  // [dataset][technique]
};

AucPrPivot auc_pr_pivot_of(const ResultsDocument& document);
void write_auc_pr_pivot_csv(const std::filesystem::path& file, const AucPrPivot& table);
// Throws vprbench::Error naming the file and the line on anything malformed.
AucPrPivot read_auc_pr_pivot_csv(const std::filesystem::path& file);

}  // namespace vprbench::results
