#pragma once
// The flags that say how a dataset folder is read, shared by every command that loads datasets (eval first):
// --format, --positive-radius, --soft-radius, --soft-tolerance, --frame-tolerance, --heading-threshold,
// --msls-subset (dataset/dataset.h, DatasetLoadOptions; docs/datasets.md).
#include <memory>

#include <CLI/CLI.hpp>

#include "vprbench/dataset/dataset.h"

namespace vprbench::cli {

struct DatasetFlags {
  std::string format, msls_subset;
  double positive_radius = 0, soft_radius = 0, heading_threshold = 0;
  std::size_t soft_tolerance = 0, frame_tolerance = 0;
  CLI::Option *positive_radius_option = nullptr, *soft_radius_option = nullptr, *heading_option = nullptr,
              *soft_tolerance_option = nullptr, *frame_tolerance_option = nullptr;

  // Throws vprbench::Error naming the flag when a value is out of range (a radius that is not positive, a soft
  // radius below the positive one).
  DatasetLoadOptions options() const;
};

void add_dataset_flags(CLI::App* sub, const std::shared_ptr<DatasetFlags>& flags);

}  // namespace vprbench::cli
