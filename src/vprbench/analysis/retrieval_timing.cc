#include "vprbench/analysis/retrieval_timing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include <time.h>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/core/parallel.h"

namespace vprbench::analysis {

namespace {

using TimingClock = std::chrono::steady_clock;

double timing_seconds_since(TimingClock::time_point start) {
  return std::chrono::duration<double>(TimingClock::now() - start).count();
}

// CPU seconds the calling thread has run.
double timing_thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// t_m is measured against at most this many synthetic refs when the dataset gives none (an eval's map size).
constexpr std::size_t kTimingSyntheticMatchMap = 1000;

Descriptor timing_perturbed_copy(const Descriptor& real, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> factor(0.95, 1.05);
  Descriptor out;
  out.values = real.values.clone();
  out.weights = real.weights.empty() ? cv::Mat() : real.weights.clone();
  cv::Mat flat = out.values.reshape(1, 1);
  if (flat.depth() == CV_32F) {
    auto* v = flat.ptr<float>();
    for (std::size_t i = 0; i < flat.total(); ++i) v[i] = static_cast<float>(v[i] * factor(rng));
  } else if (flat.depth() == CV_64F) {
    auto* v = flat.ptr<double>();
    for (std::size_t i = 0; i < flat.total(); ++i) v[i] *= factor(rng);
  }
  // Other depths (uint8 codes) stay exact copies: still distinct memory, which is what the timing needs.
  return out;
}

Descriptor timing_random_unit(std::size_t dims, int depth, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  cv::Mat row(1, static_cast<int>(dims), CV_64F);
  auto* v = row.ptr<double>();
  double norm = 0;
  for (std::size_t i = 0; i < dims; ++i) {
    v[i] = gauss(rng);
    norm += v[i] * v[i];
  }
  norm = std::sqrt(norm);
  for (std::size_t i = 0; i < dims; ++i) v[i] /= norm;
  Descriptor d;
  if (depth == CV_64F)
    d.values = row;
  else
    row.convertTo(d.values, depth);
  return d;
}

std::string timing_bytes_text(std::size_t bytes) {
  const double mib = static_cast<double>(bytes) / (1024.0 * 1024.0);
  return mib >= 1 ? fixed_text(mib, 1) + " MiB" : std::to_string(bytes) + " B";
}

}  // namespace

StreamPlan plan_stream(const std::vector<Descriptor>& block, std::size_t z) {
  if (block.empty()) throw Error("timing: the streamed block is empty");
  StreamPlan plan;
  plan.block = &block;
  plan.passes = z / block.size();
  plan.tail.assign(block.begin(), block.begin() + static_cast<long>(z % block.size()));
  return plan;
}

TopOne match_streaming(const MatchOne& match, const Descriptor& query, const StreamPlan& plan,
                       std::vector<double>& scratch) {
  const std::size_t b = plan.block->size();
  if (scratch.size() < b) scratch.resize(b);
  TopOne best;
  const auto take = [&](std::size_t offset, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      if (scratch[i] > best.score) {
        best.score = scratch[i];
        best.index = offset + i;
      }
    best.matched += n;
  };
  for (std::size_t pass = 0; pass < plan.passes; ++pass) {
    match(query, *plan.block, scratch.data());
    take(pass * b, b);
  }
  if (!plan.tail.empty()) {
    match(query, plan.tail, scratch.data());
    take(plan.passes * b, plan.tail.size());
  }
  return best;
}

double median_of(std::vector<double> samples) {
  if (samples.empty()) return std::nan("");
  std::sort(samples.begin(), samples.end());
  const std::size_t n = samples.size();
  return n % 2 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
}

void RetrievalTimingOptions::check() const {
  if (map_sizes.empty()) throw Error("--map-sizes: give at least one map size");
  for (std::size_t i = 0; i < map_sizes.size(); ++i) {
    if (map_sizes[i] < 1) throw Error("--map-sizes: each must be at least 1");
    if (i > 0 && map_sizes[i] <= map_sizes[i - 1]) throw Error("--map-sizes: must increase");
  }
  if (repeats < 1) throw Error("--repeats: must be at least 1, got " + std::to_string(repeats));
  if (min_repeats < 1) throw Error("timing: min_repeats must be at least 1");
  if (!(budget_s_per_size > 0)) throw Error("timing: the budget per map size must be positive");
  if (block_bytes < 1) throw Error("--block-mb: must be positive");
}

std::size_t descriptor_bytes(const Descriptor& d) {
  return d.values.total() * d.values.elemSize() + d.weights.total() * d.weights.elemSize();
}

std::vector<Descriptor> build_block(const RetrievalTimingInput& input, std::size_t max_z, std::size_t block_bytes,
                                    std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const bool real = !input.real_refs.empty();
  if (!real && input.synthetic_dims == 0)
    throw Error(input.name + ": no reference descriptors and no synthetic shape to time with");
  const std::size_t one = real ? descriptor_bytes(input.real_refs.front())
                               : input.synthetic_dims * (input.synthetic_depth == CV_64F ? 8 : 4);
  const std::size_t size = std::max<std::size_t>(1, std::min(max_z, block_bytes / std::max<std::size_t>(1, one)));
  std::vector<Descriptor> block;
  block.reserve(size);
  for (std::size_t i = 0; i < size; ++i) {
    if (real && i < input.real_refs.size())
      block.push_back(input.real_refs[i]);
    else if (real)
      block.push_back(timing_perturbed_copy(input.real_refs[i % input.real_refs.size()], rng));
    else
      block.push_back(timing_random_unit(input.synthetic_dims, input.synthetic_depth, rng));
  }
  return block;
}

results::TimingRun time_retrieval(const RetrievalTimingInput& input, const RetrievalTimingOptions& options) {
  options.check();
  if (!input.match) throw Error("timing: no technique");
  if (input.queries.empty()) throw Error(input.name + ": no query descriptor to time with");
  if (!input.query_images.empty() && !input.encode) throw Error(input.name + ": query images but no encoder");
  ScopedLibraryThreads single(1, 1);  // the paper's single-thread t_e and t_m; the retrieval likewise
  const ProgressStyle style = ProgressStyle::for_stderr(options.show_progress);

  const std::size_t max_z = options.map_sizes.back();
  std::vector<Descriptor> block;
  {
    Progress progress(input.name + ": building the streamed block", "blocks", 1, style);
    block = build_block(input, max_z, options.block_bytes, options.seed);
    progress.advance();
    progress.finish();
  }
  const std::size_t real_in_block = std::min(block.size(), input.real_refs.size());

  results::TimingRun run;
  run.technique = input.name;
  run.spec = input.spec;
  run.backend = input.backend;
  const DescriptorInfo info =
      input.describe ? input.describe(input.queries.front()) : describe_descriptor(input.queries.front());
  run.dims = info.dims;
  run.dtype = info.dtype;
  run.descriptor_bytes = descriptor_bytes(input.queries.front());
  run.encode_s = input.encode_s;
  run.encode_method = input.encode_method;
  run.block_descriptors = block.size();
  for (const auto& d : block) run.block_bytes += descriptor_bytes(d);
  if (real_in_block > 0) {
    run.descriptors = std::to_string(real_in_block) + " real (" + input.real_source + ")";
    if (block.size() > real_in_block)
      run.descriptors += " + " + std::to_string(block.size() - real_in_block) +
                         " synthetic (the real ones cycled, every value x a random factor in [0.95, 1.05])";
  } else {
    run.descriptors = std::to_string(block.size()) + " synthetic (random unit vectors, Gaussian, normalised)";
  }
  run.descriptors += "; streamed block of " + timing_bytes_text(run.block_bytes) + ", matched pass after pass up to Z";

  // t_m the way an eval measures it: against the dataset's map, or an eval-sized synthetic one.
  if (!input.real_refs.empty()) {
    run.match_s_per_pair = measure_match_s_per_pair(input.match, input.name, input.queries, input.real_refs);
    run.match_method = "ImageTechnique's t_m: match_one of a query against the " +
                       std::to_string(input.real_refs.size()) + " real refs / R, mean over queries";
  } else {
    const std::vector<Descriptor> map(
        block.begin(), block.begin() + static_cast<long>(std::min(block.size(), kTimingSyntheticMatchMap)));
    run.match_s_per_pair = measure_match_s_per_pair(input.match, input.name, input.queries, map);
    run.match_method = "ImageTechnique's t_m: match_one of a query against " + std::to_string(map.size()) +
                       " synthetic refs / R, mean over queries";
  }

  std::vector<double> scratch(block.size());
  // Wall seconds and thread CPU seconds of one retrieval.
  const auto retrieve_once = [&](std::size_t k, const StreamPlan& plan) {
    const double cpu0 = timing_thread_cpu_seconds();
    const auto t0 = TimingClock::now();
    Descriptor encoded;
    const Descriptor* query = &input.queries[k % input.queries.size()];
    if (!input.query_images.empty()) {
      encoded = input.encode(input.query_images[k % input.query_images.size()]);
      query = &encoded;
    }
    const TopOne best = match_streaming(input.match, *query, plan, scratch);
    const double seconds = timing_seconds_since(t0);
    const double cpu = timing_thread_cpu_seconds() - cpu0;
    if (best.matched != plan.z()) throw Error(input.name + ": the streamed match did not cover the map");
    return std::pair{seconds, cpu};
  };
  // One untimed retrieval first: the first call of a technique pays allocations no later one does.
  retrieve_once(0, plan_stream(block, std::min(block.size(), options.map_sizes.front())));

  for (const std::size_t z : options.map_sizes) {
    const StreamPlan plan = plan_stream(block, z);
    results::TimingPoint point;
    point.z = z;
    point.distinct = std::min(z, block.size());
    point.real = std::min(point.distinct, real_in_block);
    Progress progress(input.name + ": Z = " + std::to_string(z), "repeats", static_cast<std::size_t>(options.repeats),
                      style);
    const auto start = TimingClock::now();
    for (int k = 0; k < options.repeats; ++k) {
      const auto [wall, cpu] = retrieve_once(static_cast<std::size_t>(k), plan);
      point.samples_s.push_back(wall);
      point.cpu_samples_s.push_back(cpu);
      progress.advance();
      if (k + 1 >= options.min_repeats && timing_seconds_since(start) > options.budget_s_per_size) break;
    }
    progress.finish();
    point.median_s = median_of(point.samples_s);
    point.cpu_median_s = median_of(point.cpu_samples_s);
    point.min_s = *std::min_element(point.samples_s.begin(), point.samples_s.end());
    point.max_s = *std::max_element(point.samples_s.begin(), point.samples_s.end());
    point.model_s = results::modelled_retrieval_s(run.encode_s, run.match_s_per_pair, static_cast<double>(z));
    point.ratio = point.median_s / point.model_s;
    run.points.push_back(std::move(point));
  }
  if (static_cast<int>(run.points.back().samples_s.size()) < options.repeats)
    run.notes.push_back("fewer repeats than asked at the largest map sizes: each stops after " +
                        number_text(options.budget_s_per_size) + " s once " + std::to_string(options.min_repeats) +
                        " are done");
  return run;
}

}  // namespace vprbench::analysis
