#pragma once
// What `vprbench gt-sweep` asks for (pipeline/gt_sweep.h runs it; docs/gt-sweep.md).
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/dataset/dataset.h"
#include "vprbench/io/image_io.h"

namespace vprbench {

struct GtSweepCommandOptions {
  std::filesystem::path dataset;
  DatasetLoadOptions dataset_options;   // --format, --soft-radius, --database/--queries, ... (cli/dataset_flags.h)
  std::vector<std::string> techniques;  // spec strings
  std::string tolerance = "0..5";       // analysis::parse_tolerances
  std::string centre = "diagonal";      // "diagonal" | "given"
  bool swap = false;                    // also the references as queries, ground truth inverted
  std::string protocol = "standard";    // core/protocol.h
  int threads = 0;                      // 0 = all cores
  std::filesystem::path out;
  bool force = false;        // replace an earlier gt_sweep.json / gt_sweep.csv in `out`
  bool write_report = true;  // OUTDIR/report.html with the sweep's section
  bool show_progress = false;
  ImageReadOptions images;   // --max-image-pixels, --allow-damaged-images
  std::string command_line;  // recorded as "command"

  // Throws vprbench::Error naming the first bad option (no technique, no dataset, a dataset folder that is not
  // there, a bad tolerance list, centre or protocol, a bad thread count or pixel cap).
  void check() const;
};

}  // namespace vprbench
