#pragma once
// What `vprbench eval` tells the user on stderr: one line per finished run and a final table, with the
// metrics people compare first (AUC-PR, RecallRate@1/5/10/20, t_e).
#include <cstddef>
#include <string>

#include "vprbench/results/run_record.h"

namespace vprbench::pipeline {

// "[2/10] corridor x HOG: AUC-PR 0.6547, R@1 0.4685, R@5 ..., R@10 ..., R@20 — (1.23 s)"
std::string run_line(const results::RunRecord& run, std::size_t index, std::size_t total, double seconds);
// A fixed-width table of every run, one row each.
std::string final_table(const results::ResultsDocument& document);

}  // namespace vprbench::pipeline
