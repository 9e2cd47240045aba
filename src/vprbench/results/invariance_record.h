#pragma once
// The record of an invariance analysis (`vprbench invariance`): for every variation set, technique and axis,
// the two score curves and what separates them. The analysis fills it, results/invariance_json and
// results/invariance_csv write and read it, and the report renders it. Sits beside run_record.h with the
// same provenance header.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vprbench/core/timing.h"
#include "vprbench/results/run_record.h"

#include "vprbench/results/provenance.h"

namespace vprbench::results {

// One step of one axis, as one technique scored it.
struct InvariancePoint {
  double value = 0;  // the step's quantity (VariationStep::value)
  std::string label;
  std::string same_image, different_image;  // relative to the set's root
  // The technique's own similarities (higher = more similar) ...
  double same_raw = 0, different_raw = 0;
  // ... and on the common scale: divided by the keyframe's score against itself, so the keyframe scores 1.
  // A missing image scores 0 on both scales.
  double same = 0, different = 0;
  double margin = 0;  // same - (highest `different` of the axis)
  bool same_missing = false, different_missing = false;
};

struct InvarianceAxisResult {
  std::string axis, unit;
  std::vector<InvariancePoint> points;  // in step order
  double area_between = 0;              // sum over steps of same - different (metrics/invariance.h)
  std::optional<std::size_t> limit;     // index of the first step with margin <= 0; empty = never
  std::optional<double> shoelace;       // the original's value, under --protocol vprbench only
  std::size_t missing_images = 0;       // same- and different-place images not found on disk
};

struct VariationSetFacts {
  std::string name;  // unique within the document
  std::string path, layout, keyframe;
  std::size_t images = 0;          // distinct image files named by the set, keyframe included
  std::size_t missing_images = 0;  // of those, how many were not found
};

struct InvarianceRun {
  std::string set;  // VariationSetFacts::name
  TechniqueFacts technique;
  double self_score = 0;  // the keyframe against itself: the divisor of the common scale
  std::vector<InvarianceAxisResult> axes;
  TechniqueTiming timing;  // t_e and t_m as measured here (single-image maps)
  std::vector<std::string> notes;

  const InvarianceAxisResult* find_axis(const std::string& axis) const;  // nullptr when the run has none
};

struct InvarianceDocument : Provenance {
  bool complete = false;
  std::vector<VariationSetFacts> sets;
  std::vector<InvarianceRun> runs;

  const InvarianceRun* find(const std::string& set, const std::string& technique) const;
  std::vector<std::string> techniques() const;  // in order of first appearance
};

}  // namespace vprbench::results
