#pragma once

namespace vprbench::densevlad {

// A fused "GEMM + row argmax" for VLAD's hard assignment with 128 words of 128 dims (the default
// vocabulary): nearest[i] = argmax_j (x_i . c_j - |c_j|^2 / 2), which is argmin_j |x_i - c_j|^2, lowest j on
// ties. Why not sgemm + a scan: sgemm writes the n x 128 product to memory for a second pass (with OpenBLAS's
// AVX2 kernels on an AVX-512 CPU its build does not know, as max_dot_kernel.h says); this kernel keeps
// each row's 128 dot products in registers and takes the argmax there.
//
// `words_t` holds the words transposed (words_t[d * 128 + j] = c_j[d]), `half_norms[j]` = |c_j|^2 / 2.
inline constexpr int kNearestWordDims = 128;
inline constexpr int kNearestWordWords = 128;

bool nearest_word_kernel_available();  // AVX-512F at run time
void nearest_words_128(const float* rows, int n, const float* words_t, const float* half_norms, int* nearest);

}  // namespace vprbench::densevlad
