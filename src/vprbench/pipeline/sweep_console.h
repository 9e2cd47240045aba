#pragma once
// What `vprbench sweep` prints on stdout: one row per value (value | AUC-PR | R@1 | bytes | t_e (ms) |
// t_m (ms)), headed by the technique, the parameter and the dataset.
#include <string>

#include "vprbench/results/sweep_record.h"

namespace vprbench::pipeline {

std::string sweep_table(const results::SweepDocument& document);

}  // namespace vprbench::pipeline
