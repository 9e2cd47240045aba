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
// The scores come as a `scorer` that the pipeline streams in blocks (image techniques, descriptor files: no Q x R
// matrix is ever held, docs/search.md); a file that held the whole matrix is a MatrixScorer over it.
struct TechniqueOutput {
  std::shared_ptr<BlockScorer> scorer;  // Q x R similarities, higher = better, in blocks on demand
  // The scorer hands out scores read whole from a file (precomputed): nothing is matched here, so the search
  // times nothing and shows no progress, and the file's own timing stands.
  bool scores_precomputed = false;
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

// Run-wide settings a technique may use.
struct RunContext {
  int threads = 0;                          // 0 = all cores
  bool show_progress = false;               // progress on stderr (a line in place on a terminal, else lines)
  ImageReadOptions images;                  // pixel cap, damaged images refused or decoded and noted
  Protocol protocol = Protocol::kStandard;  // some techniques score differently under vprbench (e.g. L1)
  // --cache DIR: descriptors reused from and written to this cache (technique/descriptor_cache.h); empty = none.
  std::filesystem::path cache_dir;
};

class ImageTechnique;

// Another way to run the same technique, for `vprbench timing` to time side by side: e.g. a network on another
// DNN backend.
struct TechniqueVariant {
  std::string spec;     // the spec that builds it ("cnn:...,backend=cuda,target=cuda")
  std::string backend;  // what differs, as "backend/target"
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
  // Scores every query of `dataset` against every reference: a scorer for the pipeline's search to stream in
  // blocks (no Q x R matrix is made unless the technique read one whole), with its timing.
  virtual TechniqueOutput evaluate(const Dataset& dataset, const RunContext& context) = 0;
  // The technique as encode + match (ImageTechnique), for the commands that run those steps themselves
  // (invariance, timing, encode); null for one that does not work from images (precomputed scores).
  virtual const ImageTechnique* image_technique() const { return nullptr; }
  // The DNN backend its network runs on ("opencv/cpu"); "" for a technique without one.
  virtual std::string backend() const { return {}; }
  // The same technique on every other backend this build offers (none by default, and none when its spec chose
  // a backend).
  virtual std::vector<TechniqueVariant> backend_variants() const { return {}; }
};

}  // namespace vprbench
