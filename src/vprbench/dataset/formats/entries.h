#pragma once
#include "vprbench/dataset/dataset_layouts.h"
#include "vprbench/dataset/ground_truth_formats.h"

// One line per dataset format: each is defined in its own file in this folder. Add yours here and in the
// table it belongs to (ground_truth_formats.cc or dataset_layouts.cc).
namespace vprbench {
GroundTruthFormat vprbench_npy_ground_truth();
GroundTruthFormat plain_npy_ground_truth();
GroundTruthFormat csv_ground_truth();

DatasetLayout vprbench_template_layout();
DatasetLayout ground_truth_only_layout();
DatasetLayout dbstruct_mat_layout();
DatasetLayout msls_layout();
}  // namespace vprbench
