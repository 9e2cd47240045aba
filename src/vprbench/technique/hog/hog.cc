#include "vprbench/technique/hog/hog.h"

#include <cblas.h>
#include <immintrin.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/core/parallel.h"
#include "vprbench/technique/entries.h"

namespace vprbench {
namespace {

// Sums a.b and b.b in float64 over float32 (or float64) inputs in one pass over b: matching one query
// against the map is bound by reading the map, so the ref's norm comes for free with the dot product.
// Each product of two float32 values is exact in float64, as in the original's astype('float64').
struct DotNorm {
  double ab = 0, bb = 0;
};

template <typename T>
DotNorm dot_norm_scalar(const T* a, const T* b, std::size_t n) {
  double ab[4] = {0, 0, 0, 0}, bb[4] = {0, 0, 0, 0};
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4)
    for (int k = 0; k < 4; ++k) {
      ab[k] += static_cast<double>(a[i + k]) * static_cast<double>(b[i + k]);
      bb[k] += static_cast<double>(b[i + k]) * static_cast<double>(b[i + k]);
    }
  DotNorm r{(ab[0] + ab[1]) + (ab[2] + ab[3]), (bb[0] + bb[1]) + (bb[2] + bb[3])};
  for (; i < n; ++i) {
    r.ab += static_cast<double>(a[i]) * static_cast<double>(b[i]);
    r.bb += static_cast<double>(b[i]) * static_cast<double>(b[i]);
  }
  return r;
}

double hsum(__m256d v) __attribute__((target("avx2,fma")));
double hsum(__m256d v) {
  const __m128d s = _mm_add_pd(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
  return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
}

DotNorm dot_norm_avx2(const float* a, const float* b, std::size_t n) __attribute__((target("avx2,fma")));
DotNorm dot_norm_avx2(const float* a, const float* b, std::size_t n) {
  __m256d ab0 = _mm256_setzero_pd(), ab1 = _mm256_setzero_pd(), bb0 = _mm256_setzero_pd(), bb1 = _mm256_setzero_pd();
  __m256d ab2 = _mm256_setzero_pd(), ab3 = _mm256_setzero_pd(), bb2 = _mm256_setzero_pd(), bb3 = _mm256_setzero_pd();
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m256 a0 = _mm256_loadu_ps(a + i), b0 = _mm256_loadu_ps(b + i);
    const __m256 a1 = _mm256_loadu_ps(a + i + 8), b1 = _mm256_loadu_ps(b + i + 8);
    const __m256d a00 = _mm256_cvtps_pd(_mm256_castps256_ps128(a0)),
                  a01 = _mm256_cvtps_pd(_mm256_extractf128_ps(a0, 1));
    const __m256d b00 = _mm256_cvtps_pd(_mm256_castps256_ps128(b0)),
                  b01 = _mm256_cvtps_pd(_mm256_extractf128_ps(b0, 1));
    const __m256d a10 = _mm256_cvtps_pd(_mm256_castps256_ps128(a1)),
                  a11 = _mm256_cvtps_pd(_mm256_extractf128_ps(a1, 1));
    const __m256d b10 = _mm256_cvtps_pd(_mm256_castps256_ps128(b1)),
                  b11 = _mm256_cvtps_pd(_mm256_extractf128_ps(b1, 1));
    ab0 = _mm256_fmadd_pd(a00, b00, ab0);
    ab1 = _mm256_fmadd_pd(a01, b01, ab1);
    ab2 = _mm256_fmadd_pd(a10, b10, ab2);
    ab3 = _mm256_fmadd_pd(a11, b11, ab3);
    bb0 = _mm256_fmadd_pd(b00, b00, bb0);
    bb1 = _mm256_fmadd_pd(b01, b01, bb1);
    bb2 = _mm256_fmadd_pd(b10, b10, bb2);
    bb3 = _mm256_fmadd_pd(b11, b11, bb3);
  }
  DotNorm r{hsum(_mm256_add_pd(_mm256_add_pd(ab0, ab1), _mm256_add_pd(ab2, ab3))),
            hsum(_mm256_add_pd(_mm256_add_pd(bb0, bb1), _mm256_add_pd(bb2, bb3)))};
  const DotNorm tail = dot_norm_scalar(a + i, b + i, n - i);
  r.ab += tail.ab;
  r.bb += tail.bb;
  return r;
}

DotNorm dot_norm_avx2(const double* a, const double* b, std::size_t n) __attribute__((target("avx2,fma")));
DotNorm dot_norm_avx2(const double* a, const double* b, std::size_t n) {
  __m256d ab0 = _mm256_setzero_pd(), ab1 = _mm256_setzero_pd(), bb0 = _mm256_setzero_pd(), bb1 = _mm256_setzero_pd();
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256d a0 = _mm256_loadu_pd(a + i), b0 = _mm256_loadu_pd(b + i);
    const __m256d a1 = _mm256_loadu_pd(a + i + 4), b1 = _mm256_loadu_pd(b + i + 4);
    ab0 = _mm256_fmadd_pd(a0, b0, ab0);
    ab1 = _mm256_fmadd_pd(a1, b1, ab1);
    bb0 = _mm256_fmadd_pd(b0, b0, bb0);
    bb1 = _mm256_fmadd_pd(b1, b1, bb1);
  }
  DotNorm r{hsum(_mm256_add_pd(ab0, ab1)), hsum(_mm256_add_pd(bb0, bb1))};
  const DotNorm tail = dot_norm_scalar(a + i, b + i, n - i);
  r.ab += tail.ab;
  r.bb += tail.bb;
  return r;
}

bool has_avx2_fma() {
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
}

template <typename T>
DotNorm dot_norm(const T* a, const T* b, std::size_t n) {
  return has_avx2_fma() ? dot_norm_avx2(a, b, n) : dot_norm_scalar(a, b, n);
}

// What every matcher of this file needs of a descriptor: `dims` contiguous float32 or float64 values.
void check_matchable(const cv::Mat& values, std::size_t dims) {
  if (values.total() != dims || !values.isContinuous())
    throw Error("hog: descriptors of different types or sizes cannot be matched");
  if (values.depth() != CV_32F && values.depth() != CV_64F) throw Error("hog: descriptor must be float32 or float64");
}

DotNorm dot_norm_mat(const cv::Mat& a, const cv::Mat& b) {
  check_matchable(a, a.total());
  check_matchable(b, a.total());
  if (a.type() != b.type()) throw Error("hog: descriptors of different types or sizes cannot be matched");
  if (a.depth() == CV_32F) return dot_norm(a.ptr<float>(), b.ptr<float>(), a.total());
  return dot_norm(a.ptr<double>(), b.ptr<double>(), a.total());
}

// 1 / |d| in float64 for each descriptor of [begin, end). A zero descriptor gives +inf, so its row of scores is
// 0 * inf = NaN, as the original's cosine gives NaN for it.
std::vector<double> inverse_norms(const std::vector<Descriptor>& descriptors, std::size_t begin, std::size_t end,
                                  int threads) {
  std::vector<double> inv(end - begin);
  parallel_for_index(inv.size(), threads, [&](std::size_t i) {
    const DotNorm d = dot_norm_mat(descriptors[begin + i].values, descriptors[begin + i].values);
    inv[i] = 1.0 / std::sqrt(d.bb);
  });
  return inv;
}

// Columns [k0, k1) of the descriptors [begin, end), in float64 and scaled by their inverse norms: one slice of the
// L2-normalised rows the GEMM multiplies, small enough to stay in cache instead of a float64 copy of the map.
void normalised_slice(const std::vector<Descriptor>& descriptors, std::size_t begin, std::size_t end,
                      const std::vector<double>& inv_norm, int k0, int k1, double* out) {
  const int width = k1 - k0;
  for (std::size_t i = begin; i < end; ++i) {
    const cv::Mat& values = descriptors[i].values;
    double* row = out + (i - begin) * static_cast<std::size_t>(width);
    const double scale = inv_norm[i - begin];
    if (values.depth() == CV_32F) {
      const float* v = values.ptr<float>() + k0;
      for (int k = 0; k < width; ++k) row[k] = static_cast<double>(v[k]) * scale;
    } else {
      const double* v = values.ptr<double>() + k0;
      for (int k = 0; k < width; ++k) row[k] = v[k] * scale;
    }
  }
}

// Map and query tiles of at most this many descriptors, multiplied this many dimensions at a time: each slice
// is at most 2048 x 512 doubles (8 MB), while each GEMM stays large enough to run at full speed.
constexpr std::size_t kGemmTile = 2048;
constexpr int kGemmSliceDims = 512;

}  // namespace

double hog_cosine(const cv::Mat& a, const cv::Mat& b) {
  const double aa = dot_norm_mat(a, a).bb;
  const DotNorm r = dot_norm_mat(a, b);
  return r.ab / (std::sqrt(aa) * std::sqrt(r.bb));
}

void HogParams::check() const {
  auto fail = [](const std::string& what) { throw Error("hog: " + what); };
  if (size < 8 || size > 8192) fail("parameter 'size' must be between 8 and 8192, got " + std::to_string(size));
  if (cell < 1 || block < 1 || stride < 1 || bins < 1)
    fail("parameters 'cell', 'block', 'stride' and 'bins' must be positive");
  if (block > size) fail("block (" + std::to_string(block) + ") is larger than size (" + std::to_string(size) + ")");
  if (block % cell != 0)
    fail("block (" + std::to_string(block) + ") must be a multiple of cell (" + std::to_string(cell) + ")");
  // OpenCV's block normalisation reads 4 values at a time and runs past a shorter histogram (a crash).
  const int histogram = (block / cell) * (block / cell) * bins;
  if (histogram < 4)
    fail(std::string("a block histogram of ")
             .append(std::to_string(histogram))
             .append(" values ((block / cell)^2 x bins) is too small: OpenCV's HOG needs at least 4"));
  if ((size - block) % stride != 0)
    fail("size - block (" + std::to_string(size - block) + ") must be a multiple of stride (" + std::to_string(stride) +
         ")");
}

std::size_t HogParams::dims() const {
  const auto per_side = static_cast<std::size_t>((size - block) / stride + 1);
  const auto cells = static_cast<std::size_t>(block / cell);
  return per_side * per_side * cells * cells * static_cast<std::size_t>(bins);
}

HogParams HogParams::from_spec(SpecParams& params) {
  HogParams p;
  p.size = params.get_int("size", p.size, "resize target and HOG window side (pixels)");
  p.block = params.get_int("block", p.block, "HOG block side (pixels)");
  p.stride = params.get_int("stride", p.stride, "HOG block stride (pixels)");
  p.cell = params.get_int("cell", p.cell, "HOG cell side (pixels)");
  p.bins = params.get_int("bins", p.bins, "orientation bins");
  params.reject_unknown();
  p.check();
  return p;
}

HogTechnique::HogTechnique(HogParams params, std::string spec)
    : params_(params),
      spec_(std::move(spec)),
      fast_(params.size, params.block, params.stride, params.cell, params.bins),
      // The original's 5-argument constructor: aperture 1, winSigma -1, L2Hys 0.2, no gamma correction,
      // unsigned gradients (the 0-argument constructor would turn gamma correction on).
      hog_(cv::Size(params.size, params.size), cv::Size(params.block, params.block),
           cv::Size(params.stride, params.stride), cv::Size(params.cell, params.cell), params.bins) {}

Descriptor HogTechnique::encode(const cv::Mat& bgr) const {
  thread_local cv::Mat resized;  // reused: a fresh 768 KB image per call costs page faults
  cv::resize(bgr, resized, cv::Size(params_.size, params_.size), 0, 0, cv::INTER_LINEAR);
  Descriptor d;
  if (fast_.supported() && fast_.vectorised() && resized.type() == CV_8UC3) {
    d.values.create(1, static_cast<int>(fast_.dims()), CV_32F);
    fast_.compute(resized, d.values.ptr<float>());
    return d;
  }
  std::vector<float> values;
  hog_.compute(resized, values);
  d.values = cv::Mat(values, true).reshape(1, 1);
  return d;
}

void HogTechnique::match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                             Protocol /*cosine under both*/) const {
  const double qq = dot_norm_mat(query.values, query.values).bb;
  const double qnorm = std::sqrt(qq);
  for (std::size_t r = 0; r < refs.size(); ++r) {
    const DotNorm d = dot_norm_mat(query.values, refs[r].values);
    out_row[r] = d.ab / (qnorm * std::sqrt(d.bb));
  }
}

void HogTechnique::match_all(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs,
                             ScoreMatrix& out, int threads, Protocol /*cosine under both*/, Progress* progress) const {
  if (queries.empty() || refs.empty()) return;
  const int dims = static_cast<int>(queries.front().values.total());
  for (const auto* set : {&queries, &refs})
    for (const Descriptor& d : *set) check_matchable(d.values, static_cast<std::size_t>(dims));
  std::vector<double> q_slice, r_slice;
  for (std::size_t q0 = 0; q0 < queries.size(); q0 += kGemmTile) {
    const std::size_t q1 = std::min(queries.size(), q0 + kGemmTile);
    const std::vector<double> q_inv = inverse_norms(queries, q0, q1, threads);
    for (std::size_t r0 = 0; r0 < refs.size(); r0 += kGemmTile) {
      const std::size_t r1 = std::min(refs.size(), r0 + kGemmTile);
      const std::vector<double> r_inv = inverse_norms(refs, r0, r1, threads);
      // out[q0:q1, r0:r1] = sum over slices of qn[:, k0:k1] * rn[:, k0:k1]^T, written straight into the
      // row-major score matrix; the first slice overwrites (beta 0), the others add (beta 1).
      ScopedLibraryThreads blas(1, threads);  // each GEMM is big enough for every thread
      for (int k0 = 0; k0 < dims; k0 += kGemmSliceDims) {
        const int k1 = std::min(dims, k0 + kGemmSliceDims), width = k1 - k0;
        q_slice.resize((q1 - q0) * static_cast<std::size_t>(width));
        r_slice.resize((r1 - r0) * static_cast<std::size_t>(width));
        normalised_slice(queries, q0, q1, q_inv, k0, k1, q_slice.data());
        normalised_slice(refs, r0, r1, r_inv, k0, k1, r_slice.data());
        cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, static_cast<int>(q1 - q0), static_cast<int>(r1 - r0),
                    width, 1.0, q_slice.data(), width, r_slice.data(), width, k0 == 0 ? 0.0 : 1.0, out.row(q0) + r0,
                    static_cast<int>(out.cols));
      }
    }
    if (progress) progress->advance(q1 - q0);
  }
}

Descriptor HogTechnique::to_float64(const Descriptor& descriptor) const {
  Descriptor d;
  descriptor.values.convertTo(d.values, CV_64F);
  return d;
}

TechniqueEntry hog_entry() {
  return {"hog", "HOG of the whole image resized to 512x512, cosine similarity (VPR-Bench HOG_VPR.py)",
          [](const TechniqueSpec&, SpecParams& params) -> std::unique_ptr<Technique> {
            const HogParams p = HogParams::from_spec(params);
            return std::make_unique<HogTechnique>(p, params.canonical_spec());
          }};
}

}  // namespace vprbench
