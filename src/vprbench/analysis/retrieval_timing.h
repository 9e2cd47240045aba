#pragma once
// Retrieval time against map size, measured (docs/timing.md): t_R(Z) = the time to encode one query
// image, match it against Z reference descriptors with the technique's own match_one, and take the best (top-1).
// A map of 10^6 descriptors does not fit in memory (10^6 x 4096 float32 = 16 GB), so the Z references are
// streamed: one block of distinct descriptors, larger than the last-level cache (1 GiB by default), is matched
// pass after pass (and a part of it at the end) until Z have been matched; every pass reads the whole block
// from memory again, so the memory traffic is that of a real Z-reference map.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vprbench/core/progress.h"
#include "vprbench/core/protocol.h"
#include "vprbench/results/timing_record.h"
#include "vprbench/technique/image_technique.h"

namespace vprbench::analysis {

// The refs a streamed match of Z references goes through: `passes` times the whole block, then `tail` (the
// block's first Z mod B descriptors, built before the clock starts: its headers share the block's data).
struct StreamPlan {
  const std::vector<Descriptor>* block = nullptr;
  std::size_t passes = 0;
  std::vector<Descriptor> tail;
  std::size_t z() const { return passes * block->size() + tail.size(); }
};
StreamPlan plan_stream(const std::vector<Descriptor>& block, std::size_t z);

struct TopOne {
  std::size_t index = 0;  // in 0..Z-1 (pass * B + position in the block)
  double score = -std::numeric_limits<double>::infinity();
  std::size_t matched = 0;  // scores computed: Z
};

// Matches `query` against the plan's Z refs with `match`, block by block, keeping the best score (NaN never
// wins). `scratch` holds one block's scores.
TopOne match_streaming(const MatchOne& match, const Descriptor& query, const StreamPlan& plan,
                       std::vector<double>& scratch);

// The median of `samples` (mean of the middle two for an even count); NaN when empty.
double median_of(std::vector<double> samples);

struct RetrievalTimingOptions {
  std::vector<std::size_t> map_sizes{100, 1000, 10000, 100000, 1000000};  // increasing
  int repeats = 5;                                                        // timed retrievals per map size ...
  int min_repeats = 3;            // ... of which at least this many even past the budget
  double budget_s_per_size = 30;  // stop repeating a map size after this long (once min_repeats are done)
  std::size_t block_bytes = std::size_t{1} << 30;  // the streamed block's bound
  std::uint64_t seed = 1;                          // synthetic descriptors
  bool show_progress = false;
  void check() const;  // throws vprbench::Error naming the bad option
};

// What one technique's timing starts from.
struct RetrievalTimingInput {
  // How a query is matched against refs (an ImageTechnique's match_one, or a DotProductMatch's), and encoded:
  // `encode` is empty for a technique without an encoder (--dims/--dtype), whose query is then `queries[k mod n]`.
  MatchOne match;
  std::function<Descriptor(const cv::Mat&)> encode;
  std::function<DescriptorInfo(const Descriptor&)> describe;  // the technique's own; empty: describe_descriptor
  std::string name, spec, backend;
  // Decoded query images, each encoded inside the timed retrieval (repeat k uses image k mod n), with `encode`.
  std::vector<cv::Mat> query_images;
  std::optional<double> encode_s;  // t_e, measured by the caller as ImageTechnique::evaluate does
  std::string encode_method;
  std::vector<Descriptor> queries;    // encoded (or synthetic) query descriptors, for t_m
  std::vector<Descriptor> real_refs;  // the dataset's reference descriptors; may be empty
  std::string real_source;            // e.g. "corridor ref/ images"
  // For a technique with no real descriptors: the shape of its synthetic ones (DotProductMatch's).
  std::size_t synthetic_dims = 0;
  int synthetic_depth = CV_32F;
};

// The block of distinct descriptors a streamed match reads: the real refs first (at most B of them), then
// synthetic ones: when there are real refs, copies of them (cycled) with every value multiplied by a random
// factor in [0.95, 1.05] (same shape, dtype and weights, distinct memory); otherwise random unit vectors of
// `synthetic_dims` values (Gaussian, normalised). B = min(max Z, block_bytes / descriptor bytes), at least 1.
std::vector<Descriptor> build_block(const RetrievalTimingInput& input, std::size_t max_z, std::size_t block_bytes,
                                    std::uint64_t seed);
std::size_t descriptor_bytes(const Descriptor& d);

// Measures t_R(Z) for every map size (median, min, max over the repeats), t_m (measure_match_s_per_pair on the
// real refs, or on the block's first 1000 when there are none) and the model t_e + Z t_m beside it. All on the
// calling thread with OpenCV and BLAS single-threaded, like the paper's t_e and t_m.
results::TimingRun time_retrieval(const RetrievalTimingInput& input, const RetrievalTimingOptions& options);

}  // namespace vprbench::analysis
