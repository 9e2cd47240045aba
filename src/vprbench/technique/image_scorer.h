#pragma once
// The matching half of ImageTechnique::evaluate, apart from its encoding half: the encoded descriptors become a
// BlockScorer that the pipeline streams (docs/search.md). A technique whose descriptor is one dense vector
// compared by dot, cosine or L1 (ImageTechnique::dense_similarity) gets the BLAS / blocked kernels; every other
// one is matched by its own match_all, one block of refs at a time.
#include <memory>
#include <vector>

#include "vprbench/core/protocol.h"
#include "vprbench/search/block_scorer.h"
#include "vprbench/technique/image_technique.h"

namespace vprbench {

// `technique` must outlive the scorer. `threads` as RunContext::threads.
std::shared_ptr<BlockScorer> make_image_scorer(const ImageTechnique& technique, std::vector<Descriptor> queries,
                                               std::vector<Descriptor> refs, int threads, Protocol protocol);

}  // namespace vprbench
