#pragma once
// The machine's sgemm rate measured in this process, so that a search's GEMM phase can be stated as a fraction
// of what BLAS does here: measured in the same binary (the same BLAS, threads and CPU), the two rates compare
// like with like. Only run when phase logging is on (VPRBENCH_PHASES): it costs about half a second.

namespace vprbench {

// GFLOP/s of the best of three 2048 x 2048 x 2048 float32 GEMMs through the same BLAS and thread count as
// the search (2 * 2048^3 FLOPs each).
double sgemm_reference_gflops();

}  // namespace vprbench
