// Trains the regionvlad words: the technique's regions on training images, then seeded k-means.
#include "vprbench/technique/cnn/regionvlad_vocabulary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <random>

#include "vprbench/core/error.h"
#include "vprbench/io/image_io.h"
#include "vprbench/io/npy.h"
#include "vprbench/technique/cnn/regionvlad.h"
#include "vprbench/technique/densevlad/train_vocabulary.h"

namespace vprbench::cnn {

void RegionVladVocabularyOptions::check() const {
  if (datasets.empty()) throw Error("train-regionvlad-vocabulary: give at least one --dataset folder");
  if (words < 1) throw Error("train-regionvlad-vocabulary: --words must be at least 1");
  if (max_regions < 0) throw Error("train-regionvlad-vocabulary: --max-regions must be 0 (all) or more");
  if (max_iterations < 1) throw Error("train-regionvlad-vocabulary: the k-means iterations must be at least 1");
}

namespace {

// Uniform in (0, 1) from the generator's raw 32-bit output, so that the draws are the same with any
// standard library (std::uniform_*_distribution is implementation-defined).
double uniform01(std::mt19937& rng) { return (static_cast<double>(rng()) + 0.5) / 4294967296.0; }
std::size_t uniform_index(std::mt19937& rng, std::size_t n) {
  return std::min(n - 1, static_cast<std::size_t>(uniform01(rng) * static_cast<double>(n)));
}

double squared_distance(const float* x, const double* c, int dims) {
  double d = 0;
  for (int j = 0; j < dims; ++j) {
    const double t = double(x[j]) - c[j];
    d += t * t;
  }
  return d;
}

// Nearest word of every point (the lowest index on a tie, as regionvlad_vlad assigns), and its distance.
void assign(const cv::Mat& points, const std::vector<double>& centers, int words, std::vector<int>& labels,
            std::vector<double>& distances) {
  const int dims = points.cols;
  cv::parallel_for_(cv::Range(0, points.rows), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      const float* x = points.ptr<float>(i);
      int best = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (int k = 0; k < words; ++k) {
        const double d = squared_distance(x, &centers[static_cast<std::size_t>(k) * dims], dims);
        if (d < best_d) {
          best_d = d;
          best = k;
        }
      }
      labels[i] = best;
      distances[i] = best_d;
    }
  });
}

}  // namespace

cv::Mat kmeans_lloyd(const cv::Mat& points, int words, std::uint32_t seed, int max_iterations, int* iterations,
                     bool* converged) {
  CV_Assert(points.type() == CV_32F && points.isContinuous());
  const int n = points.rows, dims = points.cols;
  if (n < words)
    throw Error("train-regionvlad-vocabulary: " + std::to_string(n) + " region descriptors for " +
                std::to_string(words) +
                " words (need at least as many regions as words: more images or fewer --words)");
  std::mt19937 rng(seed);
  std::vector<double> centers(static_cast<std::size_t>(words) * dims);
  auto set_center = [&](int k, int point) {
    const float* x = points.ptr<float>(point);
    std::copy(x, x + dims, centers.begin() + static_cast<std::ptrdiff_t>(k) * dims);
  };
  // k-means++: each next word is a point drawn with probability proportional to its squared distance to
  // the nearest word so far.
  set_center(0, static_cast<int>(uniform_index(rng, static_cast<std::size_t>(n))));
  std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  for (int k = 1; k < words; ++k) {
    double total = 0;
    for (int i = 0; i < n; ++i) {
      nearest[i] =
          std::min(nearest[i], squared_distance(points.ptr<float>(i), &centers[(k - 1) * std::size_t(dims)], dims));
      total += nearest[i];
    }
    if (!(total > 0))
      throw Error("train-regionvlad-vocabulary: only " + std::to_string(k) + " distinct region descriptors for " +
                  std::to_string(words) + " words (use fewer --words or more images)");
    const double target = uniform01(rng) * total;
    double cumulative = 0;
    int chosen = -1;
    for (int i = 0; i < n; ++i) {
      cumulative += nearest[i];
      if (nearest[i] > 0 && cumulative >= target) {
        chosen = i;
        break;
      }
    }
    if (chosen < 0)  // rounding left the target past the sum: the last point that is not a word yet
      for (int i = n - 1; i >= 0 && chosen < 0; --i)
        if (nearest[i] > 0) chosen = i;
    set_center(k, chosen);
  }

  std::vector<int> labels(static_cast<std::size_t>(n), -1), previous;
  std::vector<double> distances(static_cast<std::size_t>(n));
  *converged = false;
  *iterations = 0;
  while (true) {
    previous = labels;
    assign(points, centers, words, labels, distances);
    if (labels == previous) {  // the centers are already the means of these very assignments
      *converged = true;
      break;
    }
    if (*iterations == max_iterations) break;
    ++*iterations;
    // Centers = means of their points; an empty word takes the point farthest from its own word.
    std::vector<double> sums(centers.size(), 0.0);
    std::vector<long> counts(static_cast<std::size_t>(words), 0);
    for (int i = 0; i < n; ++i) {
      const float* x = points.ptr<float>(i);
      double* s = &sums[static_cast<std::size_t>(labels[i]) * dims];
      for (int j = 0; j < dims; ++j) s[j] += x[j];
      ++counts[labels[i]];
    }
    for (int k = 0; k < words; ++k) {
      if (counts[k] > 0) continue;
      // Taken from a word with other points (there is one while a word is empty, as n >= words).
      int far = -1;
      for (int i = 0; i < n; ++i)
        if (counts[labels[i]] > 1 && (far < 0 || distances[i] > distances[far])) far = i;
      const float* x = points.ptr<float>(far);
      double* from = &sums[static_cast<std::size_t>(labels[far]) * dims];
      double* to = &sums[static_cast<std::size_t>(k) * dims];
      for (int j = 0; j < dims; ++j) {
        from[j] -= x[j];
        to[j] += x[j];
      }
      --counts[labels[far]];
      ++counts[k];
      labels[far] = k;
      distances[far] = 0;
    }
    for (int k = 0; k < words; ++k)
      for (int j = 0; j < dims; ++j) {
        const std::size_t at = static_cast<std::size_t>(k) * dims + j;
        centers[at] = sums[at] / static_cast<double>(counts[k]);
      }
  }
  cv::Mat out(words, dims, CV_32F);
  for (std::size_t i = 0; i < centers.size(); ++i) out.ptr<float>()[i] = static_cast<float>(centers[i]);
  return out;
}

RegionVladVocabularyResult train_regionvlad_vocabulary(const RegionVladVocabularyOptions& options) {
  options.check();
  const TechniqueSpec spec = parse_technique_spec(options.technique);
  if (spec.name != "regionvlad")
    throw Error("train-regionvlad-vocabulary: --technique must be a regionvlad spec, not '" + spec.text + "'");
  SpecParams params(spec.name, spec.params);
  RegionVladSetup setup = regionvlad_setup(params);  // its vocabulary= is not read: that is what we make
  const int regions = setup.regions;
  const CnnTechnique network(std::move(setup.pipeline));
  const auto images = densevlad::training_images(options.datasets);

  RegionVladVocabularyResult result;
  result.images = images.size();
  // With a cap, every image gives the same share of its regions, drawn by a generator of its own (seeded
  // from the seed and the image's index), so that the result does not depend on the order of the work.
  const std::size_t share =
      options.max_regions > 0 ? std::max<std::size_t>(1, static_cast<std::size_t>(options.max_regions) / images.size())
                              : std::numeric_limits<std::size_t>::max();
  std::vector<cv::Mat> kept;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const cv::Mat rois = regionvlad_rois(network.layer_output(network.input_blob(read_image_bgr(images[i]))), regions);
    // Rows past the image's number of regions are zero padding, not regions (a real region has an
    // activation of at least 1 in its own channel after the ReLU, so its row is never all zero).
    std::vector<int> rows;
    for (int r = 0; r < rois.rows; ++r)
      if (cv::countNonZero(rois.row(r)) > 0) rows.push_back(r);
    result.regions_found += rows.size();
    if (rows.size() > share) {
      std::seed_seq seq{options.seed, static_cast<std::uint32_t>(i)};
      std::mt19937 rng(seq);
      for (std::size_t j = 0; j < share; ++j) std::swap(rows[j], rows[j + uniform_index(rng, rows.size() - j)]);
      rows.resize(share);
      std::sort(rows.begin(), rows.end());
    }
    for (int r : rows) kept.push_back(rois.row(r));
    if (options.show_progress && (i + 1 == images.size() || (i + 1) % 20 == 0))
      std::fprintf(stderr, "\rregions: %zu/%zu images%s", i + 1, images.size(), i + 1 == images.size() ? "\n" : "");
  }
  result.regions_used = kept.size();
  if (kept.empty())
    throw Error("train-regionvlad-vocabulary: the images gave no regions (every activation of layer '" +
                network.pipeline().output + "' is below 1)");
  cv::Mat points;
  cv::vconcat(kept, points);
  result.centers =
      kmeans_lloyd(points, options.words, options.seed, options.max_iterations, &result.iterations, &result.converged);
  if (!result.converged)
    result.notes.push_back("k-means stopped after " + std::to_string(result.iterations) +
                           " iterations without converging; the words are the means of the last assignment but one");
  return result;
}

void write_regionvlad_vocabulary(const std::filesystem::path& file, const cv::Mat& centers) {
  CV_Assert(centers.type() == CV_32F && centers.isContinuous());
  write_npy(file, centers.ptr<float>(),
            {static_cast<std::size_t>(centers.rows), static_cast<std::size_t>(centers.cols)});
}

}  // namespace vprbench::cnn
