#pragma once
// What `vprbench invariance` tells the user: one line on stderr per finished run, and a table per set on
// stdout (technique, axis, area between the curves of n steps, the limit and where it falls).
#include <cstddef>
#include <string>

#include "vprbench/results/invariance_record.h"

namespace vprbench::pipeline {

// "[2/4] corridor-variations x CoHOG: yaw ABC 6.21 of 9, limit at yaw+4 (10 deg); ... (1.23 s)"
std::string invariance_run_line(const results::InvarianceRun& run, std::size_t index, std::size_t total,
                                double seconds);

// "at yaw+4 (10 deg)" (label and value), "at 10 deg" (no label), "none" (the curves never meet).
std::string limit_text(const results::InvarianceAxisResult& axis);

// A fixed-width table of `set`'s runs, one row per technique x axis, headed by the set's name and layout;
// a shoelace column when some axis has one (--protocol vprbench).
std::string invariance_table(const results::InvarianceDocument& document, const std::string& set);

}  // namespace vprbench::pipeline
