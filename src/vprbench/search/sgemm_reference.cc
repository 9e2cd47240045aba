#include "vprbench/search/sgemm_reference.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include <cblas.h>

namespace vprbench {

double sgemm_reference_gflops() {
  constexpr int n = 2048;
  std::vector<float> a(static_cast<std::size_t>(n) * n), b(a.size()), c(a.size());
  // Non-trivial values (no denormals, no zeros that a BLAS could shortcut).
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = 0.5f + static_cast<float>(i % 97) / 97.0f;
    b[i] = 0.25f + static_cast<float>(i % 89) / 89.0f;
  }
  double best = 1e30;
  for (int run = 0; run < 3; ++run) {
    const auto start = std::chrono::steady_clock::now();
    cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasTrans, n, n, n, 1.0f, a.data(), n, b.data(), n, 0.0f, c.data(), n);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return 2.0 * n * n * static_cast<double>(n) / best / 1e9;
}

}  // namespace vprbench
