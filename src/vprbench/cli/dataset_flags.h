#pragma once
// The flags that say how a dataset folder is read, shared by every command that loads datasets (eval first):
// --format, --positive-radius, --soft-radius, --soft-tolerance, --frame-tolerance, --heading-threshold,
// --msls-subset (dataset/dataset.h, DatasetLoadOptions; docs/datasets.md), and --database DIR --queries DIR: two
// loose folders in gmberton's naming read as one dataset, no dataset folder needed.
#include <memory>

#include <CLI/CLI.hpp>

#include "vprbench/dataset/dataset.h"

namespace vprbench::cli {

struct DatasetFlags {
  std::string format, msls_subset;
  std::string database, queries;  // --database/--queries: the loose folders (both or neither)
  double positive_radius = 0, soft_radius = 0, heading_threshold = 0;
  std::size_t soft_tolerance = 0, frame_tolerance = 0;
  CLI::Option *positive_radius_option = nullptr, *soft_radius_option = nullptr, *heading_option = nullptr,
              *soft_tolerance_option = nullptr, *frame_tolerance_option = nullptr, *database_option = nullptr,
              *queries_option = nullptr;

  bool loose() const { return !database.empty() || !queries.empty(); }
  // The path that stands for the loose folders where a command takes a dataset folder: their common parent
  // (load_dataset reads the two folders named in the options, and names the dataset after that parent).
  std::filesystem::path loose_dataset_path() const;

  // Throws vprbench::Error naming the flag when a value is out of range (a radius that is not positive, a soft
  // radius below the positive one).
  DatasetLoadOptions options() const;
};

// Adds the flags to `sub`. `dataset_option` is the command's own dataset argument (--dataset, --from), or null
// where it takes none: --database/--queries then exclude it, and the command needs one or the other (a usage
// error, exit 2, otherwise). The option must not be marked required.
void add_dataset_flags(CLI::App* sub, const std::shared_ptr<DatasetFlags>& flags,
                       CLI::Option* dataset_option = nullptr);

}  // namespace vprbench::cli
