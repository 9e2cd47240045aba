#pragma once
#include "vprbench/dataset/writers/dataset_writers.h"

// One line per dataset writer: each is defined in its own file in this folder and listed in dataset_writers.cc.
namespace vprbench {
DatasetWriter vprbench_template_writer();
DatasetWriter gmberton_writer();
DatasetWriter csv_lists_writer();
}  // namespace vprbench
