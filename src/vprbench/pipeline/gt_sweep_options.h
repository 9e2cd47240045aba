#pragma once
// What `vprbench gt-sweep` asks for (pipeline/gt_sweep.h runs it; docs/gt-sweep.md).
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/analysis/gt_sweep.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/pipeline/run_options.h"
#include "vprbench/results/metric_table.h"

namespace vprbench {

struct GtSweepCommandOptions : RunOptions {
  std::filesystem::path dataset;
  DatasetLoadOptions dataset_options;   // --format, --soft-radius, --database/--queries, ... (cli/dataset_flags.h)
  std::vector<std::string> techniques;  // spec strings
  std::vector<int> tolerances{0, 1, 2, 3, 4, 5};  // --tolerance, as analysis::parse_tolerances reads it
  analysis::GtCentre centre = analysis::GtCentre::kDiagonal;
  bool swap = false;  // also the references as queries, ground truth inverted
  // --rank-by: the metric the techniques are ranked by at each ground truth (any key of the metric table).
  results::MetricRef rank_by = results::MetricRef::of(results::MetricId::kAucPr);

  // Throws vprbench::Error naming the first bad option (no technique, no dataset, a dataset folder that is not
  // there, no tolerance, a bad thread count or pixel cap).
  void check() const;
};

}  // namespace vprbench
