#include "vprbench/technique/image_technique.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <future>
#include <numeric>
#include <optional>

#include "vprbench/core/error.h"
#include "vprbench/core/parallel.h"
#include "vprbench/core/phase_log.h"
#include "vprbench/core/progress.h"
#include "vprbench/io/image_io.h"
#include "vprbench/technique/encode_stage.h"
#include "vprbench/technique/image_scorer.h"

namespace vprbench {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// t_m is measured the original's way: one query against the whole map, one thread, divided by R. Timing
// every query costs as much as a single-threaded run of the whole matching, so queries are timed in an
// evenly spread order (0, Q/2, Q/4, 3Q/4, ...) until the mean is known well enough: at least the minimum
// count, then until the standard error of the mean is within kMatchTimingRelativeError of it (per-query
// times of one technique vary little, so a few queries do) or the budget is spent. The estimate is the
// same mean as before; only the number of queries averaged adapts (it was ~0.8 s of a corridor run).
constexpr double kMatchTimingBudgetS = 0.2;
constexpr std::size_t kMatchTimingMinQueries = 3;
constexpr double kMatchTimingBudgetFloat64S = 0.15;
constexpr std::size_t kMatchTimingMinQueriesFloat64 = 2;
constexpr double kMatchTimingRelativeError = 0.05;

// 0, Q/2, Q/4, 3Q/4, ...: a van der Corput order, so that any prefix samples the whole sequence.
std::vector<std::size_t> spread_order(std::size_t n) {
  std::vector<std::size_t> order;
  std::vector<bool> seen(n, false);
  for (std::size_t k = 0; order.size() < n; ++k) {
    double v = 0, base = 0.5;
    for (std::size_t bits = k; bits; bits >>= 1, base *= 0.5)
      if (bits & 1) v += base;
    const auto i = std::min(n - 1, static_cast<std::size_t>(v * static_cast<double>(n)));
    if (!seen[i]) {
      seen[i] = true;
      order.push_back(i);
    }
    if (k > 64 * n) break;  // cannot happen (every index is reached), but never loop forever
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!seen[i]) order.push_back(i);
  return order;
}

std::string depth_name(int depth);

// Mean over the timed queries of (time of match_one against the whole map) / R, each query on one thread: on
// the calling thread, or with threads > 1 that many queries at once, one per thread (the queries are timed in
// rounds, and the stopping rule is looked at after each).
double time_match_one(const MatchOne& match, const std::string& name, const std::vector<Descriptor>& queries,
                      const std::vector<Descriptor>& refs, double budget_s, std::size_t min_queries,
                      const std::function<Descriptor(std::size_t)>& query_at, int threads = 1) {
  const auto workers = static_cast<std::size_t>(std::max(1, threads));
  std::vector<std::vector<double>> rows(workers, std::vector<double>(refs.size()));
  double mean = 0, m2 = 0;  // Welford: running mean and sum of squared deviations of the per-pair times
  std::size_t timed = 0;
  const auto start = Clock::now();
  const std::vector<std::size_t> order = spread_order(queries.size());
  for (std::size_t next = 0; next < order.size();) {
    const std::size_t round = std::min(workers, order.size() - next);
    std::vector<double> per_pair(round);
    const auto time_one = [&](std::size_t k) {
      const Descriptor query = query_at(order[next + k]);
      const auto t0 = Clock::now();
      match(query, refs, rows[k].data());
      per_pair[k] = seconds_since(t0) / static_cast<double>(refs.size());
    };
    if (round == 1)
      time_one(0);
    else
      parallel_for_index(round, static_cast<int>(round), time_one);
    next += round;
    for (const double t : per_pair) {
      ++timed;
      const double delta = t - mean;
      mean += delta / static_cast<double>(timed);
      m2 += delta * (t - mean);
    }
    if (timed < min_queries) continue;
    if (seconds_since(start) > budget_s) break;
    if (timed >= 2) {
      const double standard_error = std::sqrt(m2 / static_cast<double>(timed - 1) / static_cast<double>(timed));
      if (standard_error <= kMatchTimingRelativeError * mean) break;
    }
  }
  log_phase(name + " t_m sampling (" + depth_name(refs.front().values.depth()) + ", " + std::to_string(timed) +
                " queries" + (workers > 1 ? ", " + std::to_string(workers) + " at once" : "") + ")",
            seconds_since(start));
  return mean;
}

std::string depth_name(int depth) {
  switch (depth) {
    case CV_8U:
      return "uint8";
    case CV_32F:
      return "float32";
    case CV_64F:
      return "float64";
    default:
      return "cv-depth-" + std::to_string(depth);
  }
}

}  // namespace

void ImageTechnique::match_all(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs,
                               ScoreMatrix& out, int threads, Protocol protocol, Progress* progress) const {
  ScopedLibraryThreads single(1, 1);  // the queries are already spread over our threads
  parallel_for_index(queries.size(), threads, [&](std::size_t q) {
    match_one(queries[q], refs, out.row(q), protocol);
    if (progress) progress->advance();
  });
}

void ImageTechnique::match_all_timing_rows(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs,
                                           ScoreMatrix& out, int threads, Protocol protocol, Progress* progress,
                                           std::vector<double>&) const {
  match_all(queries, refs, out, threads, protocol, progress);
}

double measure_match_s_per_pair(const ImageTechnique& technique, const std::vector<Descriptor>& queries,
                                const std::vector<Descriptor>& refs, Protocol protocol) {
  return measure_match_s_per_pair([&](const Descriptor& query, const std::vector<Descriptor>& to,
                                      double* row) { technique.match_one(query, to, row, protocol); },
                                  technique.name(), queries, refs);
}

DescriptorInfo ImageTechnique::describe(const Descriptor& descriptor) const { return describe_descriptor(descriptor); }

DescriptorInfo describe_descriptor(const Descriptor& descriptor) {
  DescriptorInfo info;
  info.dims = descriptor.values.total() * static_cast<std::size_t>(descriptor.values.channels());
  info.bytes = descriptor.values.total() * descriptor.values.elemSize();
  info.dtype = depth_name(descriptor.values.depth());
  if (!descriptor.weights.empty()) {
    info.bytes += descriptor.weights.total() * descriptor.weights.elemSize();
    info.note = std::to_string(descriptor.values.rows) + " x " + std::to_string(descriptor.values.cols) + " + " +
                std::to_string(descriptor.weights.total()) + " weights";
  }
  return info;
}

Descriptor ImageTechnique::to_float64(const Descriptor&) const { return {}; }

std::optional<DenseSimilarity> ImageTechnique::dense_similarity(Protocol) const { return std::nullopt; }

double measure_match_s_per_pair(const MatchOne& match, const std::string& name, const std::vector<Descriptor>& queries,
                                const std::vector<Descriptor>& refs) {
  if (queries.empty() || refs.empty()) throw Error(name + ": t_m needs at least one query and one ref");
  return time_match_one(match, name, queries, refs, kMatchTimingBudgetS, kMatchTimingMinQueries,
                        [&](std::size_t q) { return queries[q]; });
}

TechniqueOutput ImageTechnique::evaluate(const Dataset& dataset, const RunContext& context) {
  if (!dataset.has_images())
    throw Error(dataset.root.string() + ": technique '" + name() + "' needs the query/ and ref/ images, found none");
  const int threads = resolve_threads(context.threads);

  // The encoding half (technique/encode_stage.h): decode -> encode -> write on all cores, through the cache.
  EncodedDataset encoded = encode_dataset(*this, dataset, context);
  TechniqueOutput output;
  output.notes = std::move(encoded.notes);
  std::vector<Descriptor> queries = std::move(encoded.queries);
  std::vector<Descriptor> refs = std::move(encoded.refs);

  // The descriptors go to the scorer that the pipeline streams (matching is timed there: match_wall_s); the copies
  // are cv::Mat headers, sharing the pixels. A scorer that times every query's row as it matches gives the float32
  // t_m after the search (match_time_after_search); otherwise t_m is timed here, the paper's way.
  output.descriptor = describe(queries.front());
  output.scorer = make_image_scorer(*this, queries, refs, threads, context.protocol);
  output.match_time_after_search = output.scorer->measures_match_time();
  // The match that t_m times: this technique's own, under the run's protocol.
  const MatchOne match = [&](const Descriptor& query, const std::vector<Descriptor>& to, double* row) {
    match_one(query, to, row, context.protocol);
  };
  {
    const auto time_float32 = [&] {
      return time_match_one(match, name(), queries, refs, kMatchTimingBudgetS, kMatchTimingMinQueries,
                            [&](std::size_t q) { return queries[q]; });
    };
    std::vector<Descriptor> refs64;
    if (!to_float64(queries.front()).values.empty()) {
      // The map's float64 copy (tens of MB, mostly fresh pages) on every core, before any clock starts.
      refs64.resize(refs.size());
      parallel_for_index(refs.size(), threads, [&](std::size_t r) { refs64[r] = to_float64(refs[r]); });
    }
    const auto time_float64 = [&](int at_once) {
      return time_match_one(
          match, name(), queries, refs64, kMatchTimingBudgetFloat64S, kMatchTimingMinQueriesFloat64,
          [&](std::size_t q) { return to_float64(queries[q]); }, at_once);
    };
    ScopedLibraryThreads single(1, 1);
    if (output.match_time_after_search) {
      // Only the float64 row is timed here: its queries side by side, one per core.
      if (!refs64.empty()) output.timing.match_s_per_pair_float64 = time_float64(threads);
    } else if (refs64.empty()) {
      output.timing.match_s_per_pair = time_float32();
    } else if (threads >= 2) {
      // Each row is still one query against the whole map on one thread; with two cores to spare, the two rows
      // are timed side by side, one per core, instead of one after the other (each reads its own map copy, a
      // few MB per query: neither waits on the other; docs/techniques.md gives the check).
      auto float64 = std::async(std::launch::async, time_float64, 1);
      output.timing.match_s_per_pair = time_float32();
      output.timing.match_s_per_pair_float64 = float64.get();
    } else {
      output.timing.match_s_per_pair = time_float32();
      output.timing.match_s_per_pair_float64 = time_float64(1);
    }
  }

  output.timing.encode_s_per_image = encoded.timing.encode_s_per_image;
  output.timing.decode_s_per_image = encoded.timing.decode_s_per_image;
  output.timing.encode_wall_s = encoded.timing.encode_wall_s;
  output.timing.source = encoded.timing.source;
  return output;
}

}  // namespace vprbench
