#pragma once
#include "vprbench/dataset/ground_truth_formats.h"

// One line per dataset format: each is defined in its own file in this folder. Add yours here and in the
// table it belongs to (ground_truth_formats.cc).
namespace vprbench {
GroundTruthFormat vprbench_npy_ground_truth();
GroundTruthFormat plain_npy_ground_truth();
GroundTruthFormat csv_ground_truth();
}  // namespace vprbench
