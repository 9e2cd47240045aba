#pragma once
#include <filesystem>
#include <string>

#include "vprbench/technique/technique.h"

namespace vprbench {

// Scores computed elsewhere, in one of three forms (see docs/techniques.md):
//  (a) a VPR-Bench `precomputed_data_corrected.npy` (pickled object array of 6 items: query indices,
//      top-1 refs, top-1 scores, Q x R scores, mean encoding time, mean matching time), or a folder
//      holding one;
//  (b) a plain (Q, R) float .npy similarity matrix (`distance=true`: lower is better, negated on load);
//  (c) a folder with descriptor matrices query.npy (Q, D) and ref.npy (R, D), matched by cosine (float32 sgemm
//      in blocks, docs/search.md), or a
//      .npz bundle (np.savez, np.savez_compressed) holding them as arrays `query` and `ref` (or a
//      `similarity` matrix). Descriptors may be float16, float32 or float64.
// A `{dataset}` in the path is replaced by the dataset's name, so one spec serves several datasets.
struct PrecomputedOptions {
  std::string path;       // as given (may contain {dataset})
  bool distance = false;  // form (b): the matrix holds distances
  std::string name;       // overrides the technique name
};

class PrecomputedTechnique : public Technique {
 public:
  explicit PrecomputedTechnique(PrecomputedOptions options);
  std::string name() const override;
  std::string spec() const override;
  bool needs_images() const override { return false; }
  // Descriptor files come as a scorer (cosine by sgemm in blocks); score matrices as a MatrixScorer over them.
  TechniqueOutput evaluate(const Dataset& dataset, const RunContext& context) override;

 private:
  PrecomputedOptions options_;
};

// Loads a precomputed source for a dataset of the given name (resolving {dataset}). Scores are checked
// only for their own consistency here; the caller checks them against the dataset's sizes.
TechniqueOutput load_precomputed(const PrecomputedOptions& options, const std::string& dataset_name);

}  // namespace vprbench
