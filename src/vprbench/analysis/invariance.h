#pragma once
#include <filesystem>
// The invariance analysis of VPR-Bench (paper §4.2-4.3, §5.3): a technique matches place A's keyframe
// against every varied image of A and every image of place B along each axis of a variation set, and the
// two curves are compared (metrics/invariance.h). docs/invariance.md describes it.
#include <string>

#include "vprbench/core/progress.h"
#include "vprbench/core/protocol.h"
#include "vprbench/dataset/variations/variation_set.h"
#include "vprbench/io/image_io.h"
#include "vprbench/results/invariance_record.h"
#include "vprbench/technique/image_technique.h"

namespace vprbench::analysis {

struct InvarianceOptions {
  Protocol protocol = Protocol::kStandard;
  int threads = 0;  // 0 = all cores
  bool show_progress = false;
  ImageReadOptions images;
  std::filesystem::path cache_dir;  // --cache DIR (technique/descriptor_cache.h); empty = none
};

// The facts of a set as the document records them (images named, images missing).
results::VariationSetFacts describe_variation_set(const VariationSet& set);

// Encodes the keyframe and every distinct image of `set` once, scores each against the keyframe, puts the
// scores on the common scale (divided by the keyframe's self-score) and separates the curves per axis.
// Missing images score 0 and are counted (under kVprBench, as the original: both scores of a step are 0
// when either of its images is missing). Throws vprbench::Error when the keyframe is missing or unreadable,
// or when the self-score is not a positive finite number.
results::InvarianceRun analyse_invariance(const VariationSet& set, const ImageTechnique& technique,
                                          const std::string& technique_name, const std::string& technique_spec,
                                          const InvarianceOptions& options);

}  // namespace vprbench::analysis
