#include "vprbench/technique/densevlad/train_vocabulary.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <random>

#include <nlohmann/json.hpp>

extern "C" {
#include <vl/generic.h>
#include <vl/kmeans.h>
#include <vl/random.h>
}

#include "vprbench/core/error.h"
#include "vprbench/core/parallel.h"
#include "vprbench/core/progress.h"
#include "vprbench/core/version.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/io/image_io.h"
#include "vprbench/technique/densevlad/densevlad.h"

namespace vprbench::densevlad {

void TrainVocabularyOptions::check() const {
  if (datasets.empty()) throw Error("train-vocabulary: give at least one --dataset");
  if (words < 2 || words > 65536)
    throw Error("train-vocabulary: --words must be in 2..65536, got " + std::to_string(words));
  if (dims < 0) throw Error("train-vocabulary: --dims must be >= 0 (0 = no whitening), got " + std::to_string(dims));
  if (max_descriptors < words)
    throw Error("train-vocabulary: --max-descriptors (" + std::to_string(max_descriptors) +
                ") must be at least --words (" + std::to_string(words) + ")");
  if (kmeans_iterations < 1) throw Error("train-vocabulary: k-means needs at least one iteration");
  sift.check("train-vocabulary");
}

std::vector<std::filesystem::path> training_images(const std::vector<std::filesystem::path>& datasets) {
  std::vector<std::filesystem::path> images;
  for (const auto& dir : datasets) {
    if (!std::filesystem::is_directory(dir)) throw Error(dir.string() + ": not a folder");
    std::size_t found = 0;
    for (const char* part : {"query", "ref"}) {
      const auto folder = dir / part;
      if (!std::filesystem::is_directory(folder)) continue;
      const auto listed = list_images_by_index(folder);
      images.insert(images.end(), listed.begin(), listed.end());
      found += listed.size();
    }
    if (found == 0) throw Error(dir.string() + ": no images in query/ or ref/ to train a vocabulary on");
  }
  return images;
}

std::vector<std::filesystem::path> subsample_images(const std::vector<std::filesystem::path>& images,
                                                    std::size_t max_images, std::uint32_t seed) {
  if (max_images == 0 || images.size() <= max_images) return images;
  std::vector<std::size_t> order(images.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(seed ^ 0x9e3779b9u);
  // Partial Fisher-Yates with our own index arithmetic (no dependence on std::shuffle), then the listing's order.
  for (std::size_t i = 0; i < max_images; ++i) std::swap(order[i], order[i + rng() % (order.size() - i)]);
  order.resize(max_images);
  std::sort(order.begin(), order.end());
  std::vector<std::filesystem::path> out;
  for (const std::size_t i : order) out.push_back(images[i]);
  return out;
}

namespace {

double train_seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Up to `count` rows of a stream of blocks, chosen uniformly without replacement by `rng` (reservoir
// sampling, Algorithm R): no scale's descriptors are ever held whole. Our own index arithmetic, so the
// pick does not depend on the standard library's distributions.
class ReservoirSample {
 public:
  ReservoirSample(std::size_t count, int dims) : count_(count), dims_(dims) {}
  void add(const float* rows, int n, std::mt19937& rng) {
    for (int i = 0; i < n; ++i, ++seen_) {
      const float* row = rows + static_cast<std::size_t>(i) * dims_;
      if (seen_ < count_) {
        kept_.insert(kept_.end(), row, row + dims_);
        continue;
      }
      const std::size_t j = rng() % (seen_ + 1);
      if (j < count_) std::copy(row, row + dims_, kept_.begin() + static_cast<std::ptrdiff_t>(j * dims_));
    }
  }
  cv::Mat rows() const {
    return cv::Mat(static_cast<int>(kept_.size() / dims_), dims_, CV_32F, const_cast<float*>(kept_.data())).clone();
  }

 private:
  std::size_t count_, seen_ = 0;
  int dims_;
  std::vector<float> kept_;
};

struct KMeansDeleter {
  void operator()(VlKMeans* k) const { vl_kmeans_delete(k); }
};

cv::Mat run_kmeans(const cv::Mat& data, int words, int iterations, std::uint32_t seed, int threads, double* energy) {
  std::unique_ptr<VlKMeans, KMeansDeleter> kmeans(vl_kmeans_new(VL_TYPE_FLOAT, VlDistanceL2));
  vl_kmeans_set_algorithm(kmeans.get(), VlKMeansElkan);
  vl_kmeans_set_initialization(kmeans.get(), VlKMeansPlusPlus);
  vl_kmeans_set_max_num_iterations(kmeans.get(), iterations);
  vl_kmeans_set_num_repetitions(kmeans.get(), 1);
  vl_kmeans_set_verbosity(kmeans.get(), 0);
  // k-means++ draws from vlfeat's per-thread generator: seed it here, in the thread that clusters.
  vl_rand_seed(vl_get_rand(), seed);
  // vlfeat's k-means spreads its assignment steps over OpenMP threads: as many as we were given.
  const vl_size saved_threads = vl_get_max_threads();
  vl_set_num_threads(static_cast<vl_size>(threads));
  *energy = vl_kmeans_cluster(kmeans.get(), data.ptr<float>(), static_cast<vl_size>(data.cols),
                              static_cast<vl_size>(data.rows), static_cast<vl_size>(words));
  vl_set_num_threads(saved_threads);
  const float* centers = static_cast<const float*>(vl_kmeans_get_centers(kmeans.get()));
  return cv::Mat(words, data.cols, CV_32F, const_cast<float*>(centers)).clone();
}

}  // namespace

TrainVocabularyResult train_vocabulary(const TrainVocabularyOptions& options) {
  options.check();
  const auto listed = training_images(options.datasets);
  const auto images = subsample_images(listed, options.max_images, options.seed);
  const std::size_t n = images.size();
  const int threads = resolve_threads(options.threads);
  TrainVocabularyResult result;
  result.images = n;
  result.images_listed = listed.size();
  if (n < listed.size())
    result.notes.push_back("trained on " + std::to_string(n) + " of the " + std::to_string(listed.size()) +
                           " images (--max-images " + std::to_string(options.max_images) + ")");
  const ProgressStyle style = ProgressStyle::for_stderr(options.show_progress);

  // 1. Sample dense SIFT evenly: the same share from every image and from every scale of it.
  auto start = std::chrono::steady_clock::now();
  const std::size_t per_scale =
      std::max<std::size_t>(1, static_cast<std::size_t>(options.max_descriptors) / (n * options.sift.bin_sizes.size()));
  std::vector<cv::Mat> samples(n);
  {
    Progress progress("train-vocabulary: sampling dense SIFT", "images", n, style);
    // The images are spread over our threads already: one BLAS / OpenCV thread inside each.
    ScopedLibraryThreads single(1, 1);
    parallel_for_index(n, threads, [&](std::size_t i) {
      const cv::Mat grey = prepare_grey_image(read_image_bgr(images[i]), options.sift);
      std::mt19937 rng(options.seed * 1000003u + static_cast<std::uint32_t>(i));
      std::vector<ReservoirSample> scales(options.sift.bin_sizes.size(), ReservoirSample(per_scale, 128));
      for_each_dense_sift_block(grey, options.sift,
                                [&](int scale, const float* rows, int count) { scales[scale].add(rows, count, rng); });
      std::vector<cv::Mat> parts;
      for (const auto& s : scales) parts.push_back(s.rows());
      cv::vconcat(parts, samples[i]);
      progress.advance();
    });
    progress.finish();
  }
  cv::Mat all;
  cv::vconcat(samples, all);
  samples.clear();
  if (all.rows < options.words)
    throw Error("train-vocabulary: only " + std::to_string(all.rows) +
                " dense SIFT descriptors in the images, fewer than --words " + std::to_string(options.words));
  result.descriptors_sampled = static_cast<std::size_t>(all.rows);
  result.sample_wall_s = train_seconds_since(start);

  // 2. The visual words.
  start = std::chrono::steady_clock::now();
  if (options.show_progress)
    std::fprintf(stderr, "train-vocabulary: k-means, %d words on %d descriptors, %d threads\n", options.words, all.rows,
                 threads);
  DenseVladModel& model = result.model;
  model.sift = options.sift;
  model.centroids =
      run_kmeans(all, options.words, options.kmeans_iterations, options.seed, threads, &result.kmeans_energy);
  all.release();
  result.kmeans_wall_s = train_seconds_since(start);

  // 3. PCA-whitening of the training images' VLAD vectors.
  start = std::chrono::steady_clock::now();
  int kept_dims = 0;
  if (options.dims > 0) {
    cv::Mat vlads(static_cast<int>(n), model.vlad_dims(), CV_32F);
    {
      Progress progress("train-vocabulary: VLAD for the whitening", "images", n, style);
      ScopedLibraryThreads single(1, 1);
      parallel_for_index(n, threads, [&](std::size_t i) {
        image_vlad(read_image_bgr(images[i]), model, model.sift).copyTo(vlads.row(static_cast<int>(i)));
        progress.advance();
      });
      progress.finish();
    }
    if (n < 2)
      throw Error("train-vocabulary: PCA-whitening needs at least 2 images, got " + std::to_string(n) +
                  " (use --dims 0 to skip it)");
    PcaFitResult fit = fit_pca_whitening(vlads, options.dims);
    model.whitening = std::move(fit.whitening);
    kept_dims = model.whitening.output_dims();
    if (!fit.note.empty()) result.notes.push_back("PCA-whitening " + fit.note);
  }
  result.whitening_wall_s = train_seconds_since(start);

  nlohmann::json provenance = {
      {"tool", std::string("vprbench ") + kVersion},
      {"datasets", nlohmann::json::array()},
      {"images", n},
      {"images_listed", result.images_listed},
      {"descriptors_sampled", result.descriptors_sampled},
      {"words", options.words},
      {"dims_asked", options.dims},
      {"dims_kept", kept_dims},
      {"seed", options.seed},
      {"kmeans", "vlfeat Elkan, k-means++ init, " + std::to_string(options.kmeans_iterations) + " iterations max"},
      {"kmeans_energy", result.kmeans_energy},
  };
  for (const auto& d : options.datasets) provenance["datasets"].push_back(d.string());
  model.provenance = provenance.dump();
  return result;
}

}  // namespace vprbench::densevlad
