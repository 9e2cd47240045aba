#pragma once
// `vprbench sweep`'s plan: a base technique spec and one parameter's values (and any parameters swept in step
// with it) expand into one technique spec per value, each with a display name that says the value. The specs
// are not built here: evaluate()'s prepare step builds every one before any run, so a value the technique
// refuses fails with the technique's own message before anything is evaluated.
#include <string>
#include <vector>

namespace vprbench::analysis {

// `--param cell=8,16,32`: a spec parameter and its values, in order.
struct SweepParameter {
  std::string name;
  std::vector<std::string> values;
};

struct SweepStep {
  std::vector<std::string> values;  // one per parameter, in SweepPlan::parameters order
  std::string spec;                 // the base spec with the values added ("hog:cell=8")
  std::string name;                 // the run's display name ("hog cell=8", "hog cell=8 block=16")
};

struct SweepPlan {
  std::string base_spec;                // as given
  std::string family;                   // the technique's registry name ("hog")
  std::vector<std::string> parameters;  // the swept one first
  std::vector<SweepStep> steps;
};

// Parses `NAME=V1,V2,...`. Throws vprbench::Error naming --param on a malformed text, an empty or repeated value.
SweepParameter parse_sweep_parameter(const std::string& text);

// Throws vprbench::Error (one line) on an unknown technique, one without sweepable parameters (precomputed), a
// parameter the technique does not have (naming the ones it has), a parameter the base spec sets already or
// given twice, and parameters with different numbers of values.
SweepPlan expand_sweep(const std::string& base_spec, const std::vector<SweepParameter>& parameters);

}  // namespace vprbench::analysis
