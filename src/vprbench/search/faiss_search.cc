#include "vprbench/search/faiss_search.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>

#include <faiss/AutoTune.h>
#include <faiss/Index.h>
#include <faiss/impl/FaissException.h>
#include <faiss/index_factory.h>
#include <omp.h>

#include "vprbench/core/error.h"
#include "vprbench/core/parallel.h"

namespace vprbench {

namespace {

double faiss_seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Faiss's own message, shortened to its first line (it appends the file and line of the throw).
std::string faiss_reason(const std::exception& e) {
  std::string what = e.what();
  const auto newline = what.find('\n');
  if (newline != std::string::npos) what.resize(newline);
  return what;
}

// `train=N`: train the index on N refs rather than all of them (k-means over a million 512-d refs into 4096
// lists is most of an hour on two cores). N must be a whole number from 1 to the map's size.
std::size_t faiss_training_size(const std::string& value, std::size_t num_refs, const std::string& name) {
  const double n = std::stod(value);
  if (!(n >= 1) || n != static_cast<double>(static_cast<std::size_t>(n)) || n > static_cast<double>(num_refs))
    throw Error(name + ": train=" + value + " must be a whole number of refs from 1 to the map's " +
                std::to_string(num_refs));
  return static_cast<std::size_t>(n);
}

// Rows i * R / N for i < N: a deterministic sample spread over the whole map, whatever order it was written in.
std::vector<float> evenly_spaced_rows(const DenseMatrix& m, std::size_t count) {
  std::vector<float> out(count * m.dims);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t row = i * m.rows / count;
    std::copy(m.row(row), m.row(row) + m.dims, out.begin() + static_cast<std::ptrdiff_t>(i * m.dims));
  }
  return out;
}

}  // namespace

FaissSearchResult faiss_search(const DenseScorer& dense, const GroundTruth& gt, std::size_t k,
                               const SearchBackend& backend, int threads) {
  const std::string name = "--search " + backend.text();
  if (!is_inner_product(dense.similarity()))
    throw Error(name + ": the technique compares by " + dense_similarity_name(dense.similarity()) +
                ", which no Faiss index serves; use --search exact");
  const auto zero = [](const std::vector<bool>& v) { return std::count(v.begin(), v.end(), true); };
  if (zero(dense.zero_queries()) || zero(dense.zero_refs()))
    throw Error(name + ": " + std::to_string(zero(dense.zero_queries())) + " query and " +
                std::to_string(zero(dense.zero_refs())) +
                " reference descriptors are zero (their cosine is undefined); use --search exact");
  const DenseMatrix& queries = dense.queries();
  const DenseMatrix& refs = dense.refs();
  const std::size_t num_queries = queries.rows, num_refs = refs.rows;
  if (gt.num_queries() != num_queries)
    throw Error(name + ": " + std::to_string(num_queries) + " queries but the ground truth has " +
                std::to_string(gt.num_queries()));
  const std::size_t keep = std::min(k, num_refs);
  FaissSearchResult result;
  result.metric = "inner product";
  std::vector<float> distances(num_queries * std::max<std::size_t>(keep, 1));
  // (A unique_ptr rather than a vector: GCC 12 warns falsely about freeing a vector of int64 here.)
  const std::unique_ptr<faiss::Index::idx_t[]> labels(new faiss::Index::idx_t[distances.size()]);
  std::fill(labels.get(), labels.get() + distances.size(), faiss::Index::idx_t{-1});
  omp_set_num_threads(resolve_threads(threads));
  try {
    std::unique_ptr<faiss::Index> index(
        faiss::index_factory(static_cast<int>(refs.dims), backend.faiss_factory.c_str(), faiss::METRIC_INNER_PRODUCT));
    faiss::ParameterSpace space;
    std::size_t train_refs = num_refs;
    for (const auto& [key, value] : backend.parameters) {
      if (key == "train") {
        train_refs = faiss_training_size(value, num_refs, name);
        continue;
      }
      space.set_index_parameter(index.get(), key, std::stod(value));
    }
    auto t0 = std::chrono::steady_clock::now();
    if (!index->is_trained) {
      if (train_refs == num_refs) {
        index->train(static_cast<faiss::Index::idx_t>(num_refs), refs.values.data());
      } else {
        const std::vector<float> sample = evenly_spaced_rows(refs, train_refs);
        index->train(static_cast<faiss::Index::idx_t>(train_refs), sample.data());
      }
    }
    result.train_s = faiss_seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    index->add(static_cast<faiss::Index::idx_t>(num_refs), refs.values.data());
    result.add_s = faiss_seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    if (keep > 0 && num_queries > 0)
      index->search(static_cast<faiss::Index::idx_t>(num_queries), queries.values.data(),
                    static_cast<faiss::Index::idx_t>(keep), distances.data(), labels.get());
    result.search_s = faiss_seconds_since(t0);
  } catch (const faiss::FaissException& e) {
    throw Error(name + ": Faiss refused it: " + faiss_reason(e));
  }
  result.rankings.resize(num_queries);
  for (std::size_t q = 0; q < num_queries; ++q) {
    QueryRanking& r = result.rankings[q];
    r.top1_score = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < keep; ++i) {
      const faiss::Index::idx_t label = labels[q * keep + i];
      if (label < 0) continue;  // fewer than K found (an IVF probing too few lists)
      r.top_refs.push_back(static_cast<int>(label));
      r.top_scores.push_back(distances[q * keep + i]);
    }
    if (!r.top_refs.empty()) {
      r.top1_ref = r.top_refs.front();
      r.top1_score = r.top_scores.front();
    }
    for (const int g : gt.refs[q]) {
      const auto it = std::find(r.top_refs.begin(), r.top_refs.end(), g);
      if (it != r.top_refs.end()) r.gt_ranks.push_back(static_cast<std::size_t>(it - r.top_refs.begin()));
    }
    std::sort(r.gt_ranks.begin(), r.gt_ranks.end());
  }
  return result;
}

}  // namespace vprbench
