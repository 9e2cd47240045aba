#pragma once
// The facts a technique reports about one run besides its scores: how it was timed and how large its
// descriptors are. Value types below both metrics/ (RMF, PCU use the timing) and technique/ (which fills them).
#include <cstddef>
#include <optional>
#include <string>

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
  std::size_t dims = 0;   // number of values per image
  std::size_t bytes = 0;  // storage per image
  std::string dtype;      // "float32", "float64", ...
  std::string note;       // e.g. "961 blocks x 32 + 961 goodness weights"
};

}  // namespace vprbench
