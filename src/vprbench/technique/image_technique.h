#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "vprbench/core/progress.h"
#include "vprbench/search/dense_scorer.h"
#include "vprbench/technique/technique.h"

namespace vprbench {

// One image's descriptor. Most techniques fill `values` with a single row (1 x D, CV_32F or CV_64F).
// Structured techniques use several rows (CoHOG: one row per block) and per-row `weights` (1 x N).
struct Descriptor {
  cv::Mat values;
  cv::Mat weights;  // optional
  // Optional, technique-private: what a matcher may use to go faster (CoHOG: the cells its blocks are made
  // of, cohog/cell_matcher.h). Not part of the descriptor's size; a copy without it matches the slow way.
  cv::Mat aux{};  // (a default initializer: brace-initialised descriptors need not name it)
};

// Base of every technique that turns images into descriptors: the paper's three-function template
// (compute_map_features = encode over the refs, compute_query_desc = encode, perform_VPR = match_one).
// `evaluate` decodes every image (RunContext::images: pixel cap, damaged images refused or noted), encodes
// on all threads (progress on stderr), hands the descriptors over as a BlockScorer (image_scorer.h: the pipeline
// streams the matching), and times it the paper's way:
//   t_e = mean single-thread encode time of one query image (decode excluded, reported apart);
//   t_m = mean over queries of (time of match_one against the whole map) / R.
class ImageTechnique : public Technique {
 public:
  // Encodes one 8-bit BGR image. Called from several threads at once: must not mutate shared state.
  virtual Descriptor encode(const cv::Mat& bgr) const = 0;
  // Techniques that encode several images faster at once (a batched network, a Python encode_batch) return the
  // most images they take per call: the encode stage (encode_stage.h) then decodes that many per worker and calls
  // encode_batch, and each image's t_e is the batch's encode time divided by its size. 1 (the default): encode()
  // per image, each timed alone.
  virtual std::size_t encode_batch_size() const { return 1; }
  // One descriptor per image of `bgr` (8-bit BGR, at most encode_batch_size() of them), in order. Called from
  // several threads at once, like encode. Default: encode() each.
  virtual std::vector<Descriptor> encode_batch(const std::vector<cv::Mat>& bgr) const {
    std::vector<Descriptor> out;
    out.reserve(bgr.size());
    for (const cv::Mat& image : bgr) out.push_back(encode(image));
    return out;
  }
  // Scores one query against every ref into out_row[0..R-1] (higher = more similar). The protocol comes
  // with every call (RunContext::protocol in evaluate) because a few scores depend on it (cnn's L1); a
  // technique never stores it.
  virtual void match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                         Protocol protocol) const = 0;
  // Scores all queries against all refs. Default: match_one per query on all threads. Override to batch.
  // Reports query rows as they are done to `progress` (may be null; thread-safe), so that a long
  // matching shows life.
  virtual void match_all(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs, ScoreMatrix& out,
                         int threads, Protocol protocol, Progress* progress) const;
  // match_all that also times the rows it computes the way t_m is defined: where query q's row is matched alone,
  // against every ref of `refs`, on one thread, row_seconds[q] (size Q, NaN on entry) receives its seconds; rows
  // matched otherwise stay NaN. The image scorer then takes t_m from the matching itself instead of timing
  // queries apart (docs/techniques.md). Default: match_all, no row timed.
  virtual void match_all_timing_rows(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs,
                                     ScoreMatrix& out, int threads, Protocol protocol, Progress* progress,
                                     std::vector<double>& row_seconds) const;
  // Whether match_all_timing_rows times rows at all (then t_m waits for the search). Default: no.
  virtual bool times_rows_in_match_all() const { return false; }
  // Techniques whose descriptor is one dense row compared by a kernel of search/ (dot, cosine, L1) say which,
  // under `protocol`: they are then matched in blocks by sgemm or the blocked L1 kernel (docs/search.md), and
  // may be searched by a Faiss index. Their match_one must compute the same score (up to float rounding).
  // Default: none (match_all on blocks of refs).
  virtual std::optional<DenseSimilarity> dense_similarity(Protocol protocol) const;
  // Size of one descriptor, for the descriptor-size analysis.
  virtual DescriptorInfo describe(const Descriptor& descriptor) const;
  // A float64 copy of a descriptor for the paper's float64 t_m row; return an empty Descriptor (the
  // default) when the technique has no float64 variant.
  virtual Descriptor to_float64(const Descriptor& descriptor) const;

  // Encodes and hands the descriptors over as a scorer (image_scorer.h); evaluate() also matches them all.
  TechniqueOutput evaluate(const Dataset& dataset, const RunContext& context) override;
  const ImageTechnique* image_technique() const override { return this; }
};

// One query against every ref of `refs` into out_row[0..R-1]: what t_m times. An ImageTechnique's match_one under
// a protocol, or another matching of descriptors (`vprbench timing`'s plain dot product of --dims/--dtype).
using MatchOne = std::function<void(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row)>;

// t_m exactly as `evaluate` measures it (one query against all of `refs` with `match` on the calling thread,
// divided by R; the mean over queries in a spread order until a 0.2 s budget is spent, at least 3). For
// `vprbench timing`, which puts it beside the measured retrieval time. Call with the libraries single-threaded
// (ScopedLibraryThreads(1, 1)), as evaluate does. `name` names the technique in errors.
double measure_match_s_per_pair(const MatchOne& match, const std::string& name, const std::vector<Descriptor>& queries,
                                const std::vector<Descriptor>& refs);

// The same for an ImageTechnique's own match_one under `protocol`.
double measure_match_s_per_pair(const ImageTechnique& technique, const std::vector<Descriptor>& queries,
                                const std::vector<Descriptor>& refs, Protocol protocol);

// What ImageTechnique::describe says of any descriptor: its values' count, bytes and type, and weights if any.
DescriptorInfo describe_descriptor(const Descriptor& descriptor);

}  // namespace vprbench
