#pragma once
#include <cstddef>

namespace vprbench::cohog {

// A fused "GEMM + row max" kernel for CoHOG's regional matching: best[i] = max_j <a_i, b_j>, without
// writing the m x n product anywhere. Why not sgemm + max: with depth 32 the product is as large as
// the work, and OpenBLAS picks its kernels by CPU model, so on an AVX-512 CPU that its build does not
// know (Debian's 0.3.21 does not know AVX-512 AMD EPYCs) it runs its AVX2 (Haswell) kernels; this kernel
// keeps the dot products in AVX-512 registers and takes the max there (see bench/README.md for the rates).
//
// `at` holds the m query rows transposed: at[k * m_padded + i], m_padded a multiple of kRowsPerGroup
// (padding columns are ignored). `b` holds the n ref rows row-major (n x depth). best has m_padded slots.
inline constexpr int kRowsPerGroup = 32;

bool max_dot_kernel_available();  // AVX-512F at run time
void max_dots(const float* at, int m_padded, int depth, const float* b, int n, float* best);
// float64 (the paper's float64 t_m row): m_padded a multiple of 16 suffices, kRowsPerGroup works too.
void max_dots(const double* at, int m_padded, int depth, const double* b, int n, double* best);

}  // namespace vprbench::cohog
