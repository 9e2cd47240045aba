#pragma once
#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vprbench/core/protocol.h"
#include "vprbench/core/timing.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/io/image_io.h"
#include "vprbench/search/block_scorer.h"
#include "vprbench/search/score_matrix.h"

namespace vprbench {

// Everything a technique produces on one dataset.
// The scores come one of two ways: a `scorer` that the pipeline streams in blocks (image techniques, descriptor
// files: no Q x R matrix is ever held, docs/search.md), or, where a file held the whole matrix, `scores`.
struct TechniqueOutput {
  ScoreMatrix scores;                   // Q x R similarities, higher = better (when `scorer` is null)
  std::shared_ptr<BlockScorer> scorer;  // scores on demand, in blocks (when set, `scores` is empty)
  // The scorer's kernel time over Q x R is the matching time per pair (descriptor files: nothing else timed it).
  bool match_time_from_scorer = false;
  // The scorer gives t_m after the search (BlockScorer::match_s_per_pair_after_search): finish_match_timing.
  bool match_time_after_search = false;
  TechniqueTiming timing;
  std::optional<DescriptorInfo> descriptor;
  std::vector<std::string> notes;  // for the run's notes in results.json (e.g. damaged images decoded anyway)
};

// After the search of output.scorer: t_m from the scorer where it measures it (match_time_after_search), and
// how, appended to timing.source. Nothing otherwise.
void finish_match_timing(TechniqueOutput& output);

// Fills output.scores from output.scorer (one block of every query x every ref) and drops the scorer; adds the
// time it took to timing.match_wall_s. Nothing when there is no scorer.
void materialise_scores(TechniqueOutput& output);

// Run-wide settings a technique may use.
struct RunContext {
  int threads = 0;                          // 0 = all cores
  bool show_progress = false;               // progress on stderr (a line in place on a terminal, else lines)
  ImageReadOptions images;                  // pixel cap, damaged images refused or decoded and noted
  Protocol protocol = Protocol::kStandard;  // some techniques score differently under vprbench (e.g. L1)
  // --cache DIR: descriptors reused from and written to this cache (technique/descriptor_cache.h); empty = none.
  std::filesystem::path cache_dir;
};

// One VPR technique. Built-in image techniques derive from ImageTechnique (image_technique.h), which
// implements `evaluate` from encode + match with the paper's timing; precomputed data implements it
// directly. Adding a technique is one file and one line in the registry.
class Technique {
 public:
  virtual ~Technique() = default;
  // Short name used in tables and file names ("hog", "NetVLAD" for a precomputed folder, ...).
  virtual std::string name() const = 0;
  // The full spec with every parameter, defaults included, so a result says how it was made.
  virtual std::string spec() const = 0;
  // True when the technique needs the dataset's images (false for precomputed scores).
  virtual bool needs_images() const { return true; }
  // Scores every query of `dataset` against every reference: the full matrix in `scores`.
  virtual TechniqueOutput evaluate(const Dataset& dataset, const RunContext& context) = 0;
  // The same, but the scores may come as a `scorer` for the pipeline to stream in blocks (no Q x R matrix):
  // what `vprbench eval` calls. Default: evaluate().
  virtual TechniqueOutput evaluate_streamed(const Dataset& dataset, const RunContext& context) {
    return evaluate(dataset, context);
  }
};

}  // namespace vprbench
