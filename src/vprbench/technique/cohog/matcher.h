#pragma once
#include <cstddef>
#include <vector>

#include "vprbench/technique/image_technique.h"

namespace vprbench::cohog {

// CoHOG's convolutional regional matching. A descriptor is `values` (blocks x depth, CV_32F or CV_64F,
// each block L2-normalised) and `weights` (1 x blocks CV_32F goodness). The score of query q against
// ref r is
//     S = sum_i g_i max_j <q_i, r_j> / sum_i g_i
// over the query's blocks (i) and all the ref's blocks (j), rounded to float32 as the original's
// confusion_vector is; NaN when the query keeps no block or either image is blank (NaN values).
//
// The products are GEMMs (see MatchKernel below for the fused float32 kernel): the kept blocks (g != 0) of a batch of
// queries are stacked into one matrix and multiplied, one row tile at a time, by each ref's block matrix (sgemm, or
// dgemm for float64 descriptors); the row max and the weighted sum are taken on the tile while it is still in cache.

// Which float32 kernel matches, passed to the functions below: kAuto (the default, what CohogTechnique uses) = the
// shared-cell kernel (cell_matcher.h) where every descriptor carries its cells (Descriptor::aux) and the CPU has
// AVX-512, else the fused AVX-512 GEMM + row max on blocks (max_dot_kernel.h), else sgemm + row max; kBlocks skips
// the shared-cell kernel, kSgemm forces sgemm (tests and benchmarks compare them). Float64 descriptors (the
// float64 t_m row): the shared-cell kernel in float64 where their factors are float64 too (kAuto), else the fused
// kernel in float64 (kBlocks) or dgemm.
enum class MatchKernel { kAuto, kBlocks, kSgemm };

// Scores queries [q_begin, q_end) against every ref, on the calling thread, into
// out[(q - q_begin) * out_stride + r]. Where the shared-cell kernel matches (one query at a time against every
// ref), row_seconds (when given) receives the seconds each query's row took, [q - q_begin]; left as it is
// otherwise.
void match_range(const std::vector<Descriptor>& queries, std::size_t q_begin, std::size_t q_end,
                 const std::vector<Descriptor>& refs, double* out, std::size_t out_stride,
                 double* row_seconds = nullptr, MatchKernel kernel = MatchKernel::kAuto);

// Every query against every ref on `threads` threads (query batches of about kBatchRows kept blocks
// each; BLAS single-threaded inside each). row_seconds (size Q) as match_range's.
void match_all_threads(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs, double* out,
                       int threads, Progress* progress = nullptr, double* row_seconds = nullptr,
                       MatchKernel kernel = MatchKernel::kAuto);

// Floating-point operations the GEMMs of a full match perform (2 x kept query blocks x ref blocks x
// depth, blank images excluded): the matcher's work, for its GFLOP/s.
double match_flops(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs);
// FLOPs actually performed by the kernel that `kernel` picks for these descriptors (the shared-cell kernel's count
// where it applies, padded lanes included; else match_flops).
double match_flops_done(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs,
                        MatchKernel kernel = MatchKernel::kAuto);

// Rows of A stacked per GEMM tile and the target number of kept blocks per parallel task.
inline constexpr int kTileRows = 256;
inline constexpr std::size_t kBatchRows = 2048;

}  // namespace vprbench::cohog
