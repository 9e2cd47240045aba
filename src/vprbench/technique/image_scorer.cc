#include "vprbench/technique/image_scorer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "vprbench/core/error.h"
#include "vprbench/core/parallel.h"
#include "vprbench/search/dense_scorer.h"

namespace vprbench {

namespace {

// Scores by the technique's own match_all on blocks of refs: the scores are the ones it gave on the whole map.
class MatchAllScorer : public BlockScorer {
 public:
  MatchAllScorer(const ImageTechnique& technique, std::vector<Descriptor> queries, std::vector<Descriptor> refs,
                 int threads, Protocol protocol)
      : technique_(technique),
        queries_(std::move(queries)),
        refs_(std::move(refs)),
        threads_(threads),
        protocol_(protocol) {}
  std::size_t num_queries() const override { return queries_.size(); }
  std::size_t num_refs() const override { return refs_.size(); }

  void score_block(std::size_t q0, std::size_t q1, std::size_t r0, std::size_t r1, double* out,
                   std::size_t ld) override {
    const auto start = std::chrono::steady_clock::now();
    // Descriptors share their pixels (cv::Mat): these copies are headers only.
    const std::vector<Descriptor> queries(queries_.begin() + static_cast<long>(q0),
                                          queries_.begin() + static_cast<long>(q1));
    const std::vector<Descriptor> refs(refs_.begin() + static_cast<long>(r0), refs_.begin() + static_cast<long>(r1));
    ScoreMatrix block(q1 - q0, r1 - r0);
    // Rows against the whole map are t_m's own measurement where the technique times them; a row cut into blocks
    // of refs is not (its pieces ran apart), so those queries are timed apart after the search.
    std::vector<double> seconds(q1 - q0, kNotTimed);
    if (r0 == 0 && r1 == refs_.size())
      technique_.match_all_timing_rows(queries, refs, block, threads_, protocol_, nullptr, seconds);
    else
      technique_.match_all(queries, refs, block, threads_, protocol_, nullptr);
    std::copy(seconds.begin(), seconds.end(), row_seconds_.begin() + static_cast<long>(q0));
    for (std::size_t i = 0; i < block.rows; ++i) std::copy(block.row(i), block.row(i) + block.cols, out + i * ld);
    kernel_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  void score_pairs(std::size_t q, const std::vector<int>& refs, double* out) const override {
    std::vector<Descriptor> some;
    some.reserve(refs.size());
    for (const int r : refs) some.push_back(refs_[static_cast<std::size_t>(r)]);
    technique_.match_one(queries_[q], some, out, protocol_);
  }

  bool measures_match_time() const override { return technique_.times_rows_in_match_all(); }

  std::optional<MatchTimeMeasurement> match_s_per_pair_after_search() override {
    if (queries_.empty() || refs_.empty()) return std::nullopt;
    MatchTimeMeasurement m;
    if (std::all_of(row_seconds_.begin(), row_seconds_.end(), [](double s) { return std::isfinite(s); })) {
      double sum = 0;
      for (const double s : row_seconds_) sum += s;
      m.seconds_per_pair = sum / static_cast<double>(queries_.size()) / static_cast<double>(refs_.size());
      m.from_search_rows = true;
      m.queries = queries_.size();
      return m;
    }
    const ScopedLibraryThreads single(1, 1);
    m.seconds_per_pair = measure_match_s_per_pair(technique_, queries_, refs_, protocol_);
    return m;
  }

 private:
  static constexpr double kNotTimed = std::numeric_limits<double>::quiet_NaN();
  const ImageTechnique& technique_;
  std::vector<Descriptor> queries_, refs_;
  int threads_;
  Protocol protocol_;
  std::vector<double> row_seconds_ = std::vector<double>(queries_.size(), kNotTimed);  // per query, NaN: not timed
};

// The descriptors as one float32 matrix (each flattened in memory order, as match_one reads it), when every one is
// a continuous single-channel float array of the same size without weights (else nullopt).
std::optional<DenseMatrix> dense_rows(const std::vector<Descriptor>& descriptors) {
  DenseMatrix m;
  m.rows = descriptors.size();
  m.dims = descriptors.empty() ? 0 : descriptors.front().values.total();
  m.values.reserve(m.rows * m.dims);
  for (const auto& d : descriptors) {
    const cv::Mat& v = d.values;
    if (!v.isContinuous() || v.total() != m.dims || v.channels() != 1 || !d.weights.empty() ||
        (v.depth() != CV_32F && v.depth() != CV_64F))
      return std::nullopt;
    cv::Mat f;
    v.convertTo(f, CV_32F);
    const float* p = f.ptr<float>();
    m.values.insert(m.values.end(), p, p + m.dims);
  }
  return m;
}

}  // namespace

std::shared_ptr<BlockScorer> make_image_scorer(const ImageTechnique& technique, std::vector<Descriptor> queries,
                                               std::vector<Descriptor> refs, int threads, Protocol protocol) {
  if (const auto similarity = technique.dense_similarity(protocol)) {
    auto q = dense_rows(queries);
    auto r = q ? dense_rows(refs) : std::nullopt;
    if (q && r) {
      queries.clear();
      refs.clear();
      return std::make_shared<DenseScorer>(std::move(*q), std::move(*r), *similarity, threads);
    }
  }
  return std::make_shared<MatchAllScorer>(technique, std::move(queries), std::move(refs), threads, protocol);
}

}  // namespace vprbench
