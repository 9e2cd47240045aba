// TEMPORARY STUB (issue 10, report helper): the real invariance_json.cc is written by another helper. This file
// only lets this branch link; the lead deletes it at merge.
#include "vprbench/core/error.h"
#include "vprbench/results/invariance_json.h"

namespace vprbench::results {

void write_invariance_json(const InvarianceDocument&, const std::filesystem::path& file) {
  throw Error(file.string() + ": write_invariance_json: not yet (stub on this branch)");
}

InvarianceDocument read_invariance_json(const std::filesystem::path& file) {
  throw Error(file.string() + ": read_invariance_json: not yet (stub on this branch)");
}

}  // namespace vprbench::results
