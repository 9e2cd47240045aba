#pragma once
// A made-up invariance record with every field set (two sets, two techniques, several axes, a NaN raw score,
// a missing image, a limit and none, shoelace present and absent, notes, partly absent timing), for the
// round-trip tests of invariance.json and invariance.csv and for the report's tests. Nothing here is a
// measurement.
#include "vprbench/results/invariance_record.h"

namespace vprbench::testing {

results::InvarianceDocument sample_invariance_document();

}  // namespace vprbench::testing
