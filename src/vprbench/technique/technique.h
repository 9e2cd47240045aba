#pragma once
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vprbench/dataset/dataset.h"
#include "vprbench/search/score_matrix.h"

namespace vprbench {

// How a technique's scores were timed, in the paper's terms. Absent values are unknown.
struct TechniqueTiming {
  std::optional<double> encode_s_per_image;        // t_e: one query image, one thread, decode excluded
  std::optional<double> match_s_per_pair;          // t_m: one query vs the map, divided by R
  std::optional<double> match_s_per_pair_float64;  // t_m with descriptors in float64 (the paper's 2nd row)
  std::optional<double> decode_s_per_image;        // image decoding, reported apart
  std::optional<double> model_load_s;              // loading model files, once per run
  std::optional<double> encode_wall_s;             // wall time of encoding every image on all threads
  std::optional<double> match_wall_s;              // wall time of the whole Q x R matching
  std::string source;                              // "measured" or where the figures came from
};

// Size of one image's descriptor.
struct DescriptorInfo {
  std::size_t dims = 0;     // number of values per image
  std::size_t bytes = 0;    // storage per image
  std::string dtype;        // "float32", "float64", ...
  std::string note;         // e.g. "961 blocks x 32 + 961 goodness weights"
};

// Everything a technique produces on one dataset.
struct TechniqueOutput {
  ScoreMatrix scores;  // Q x R similarities, higher = better
  TechniqueTiming timing;
  std::optional<DescriptorInfo> descriptor;
};

// Run-wide settings a technique may use.
struct RunContext {
  int threads = 0;            // 0 = all cores
  bool show_progress = false; // progress lines on stderr
  std::string protocol = "standard";  // some techniques score differently under "vprbench" (e.g. L1)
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
  // For techniques that carry their own sizes (precomputed): the (Q, R) they hold, read cheaply.
  virtual std::optional<std::pair<std::size_t, std::size_t>> known_shape() const { return std::nullopt; }
  // Scores every query of `dataset` against every reference.
  virtual TechniqueOutput evaluate(const Dataset& dataset, const RunContext& context) = 0;
};

}  // namespace vprbench
