#pragma once
// The machine `vprbench timing` measured on: CPU, cores, cache, the BLAS library linked and its core type and
// threads, OpenCV and its DNN backends/targets, and the load average.
#include <string>
#include <utility>
#include <vector>

#include "vprbench/results/timing_record.h"

namespace vprbench::pipeline {

// Everything but load_after, and threads_used = 1 (the timed retrieval's).
results::TimingMachine probe_timing_machine();
// /proc/loadavg's first three fields ("1.52 1.20 0.98"), or "unknown".
std::string load_average_text();

}  // namespace vprbench::pipeline
