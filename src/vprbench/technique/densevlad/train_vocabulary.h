#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/technique/densevlad/vocabulary_file.h"

namespace vprbench::densevlad {

struct TrainVocabularyOptions {
  std::vector<std::filesystem::path> datasets;  // VPR-Bench folders: every image of query/ and ref/ is used
  int words = 128;                              // K
  int dims = 4096;                              // PCA-whitening output size asked for
  long max_descriptors = 200000;                // dense SIFT descriptors sampled for k-means, over all images
  // At most this many images are read (0 = all): above it, a seeded random subset of that size, in the
  // listing's order, is used both for the k-means sample and for the PCA-whitening. The whitening's cost
  // is O(N^2 x 16384) time and N x 16384 floats, so 2000 images are about 70 GFLOP and 130 MB.
  std::size_t max_images = 2000;
  std::uint32_t seed = 0;
  int kmeans_iterations = 100;
  DenseSiftOptions sift;
  int threads = 0;  // 0 = all cores
  bool show_progress = false;

  void check() const;  // throws vprbench::Error naming the option
};

struct TrainVocabularyResult {
  DenseVladModel model;
  std::size_t images = 0;                                             // images used (after max_images)
  std::size_t images_listed = 0;                                      // images found in the datasets
  double sample_wall_s = 0, kmeans_wall_s = 0, whitening_wall_s = 0;  // wall time of each stage
  std::size_t descriptors_sampled = 0;
  double kmeans_energy = 0;
  std::vector<std::string> notes;  // what the user should know (e.g. fewer PCA dims than asked)
};

// The images a training run reads: query/ then ref/ of each dataset, in integer order. Throws when a
// folder has neither.
std::vector<std::filesystem::path> training_images(const std::vector<std::filesystem::path>& datasets);

// Up to `max_images` of `images` (all when max_images is 0 or not below their number): a subset drawn
// without replacement by a generator seeded with `seed`, kept in the listing's order.
std::vector<std::filesystem::path> subsample_images(const std::vector<std::filesystem::path>& images,
                                                    std::size_t max_images, std::uint32_t seed);

// Trains the words (k-means++ then Elkan k-means of vlfeat, seeded) on dense SIFT sampled evenly over the
// images, then the PCA-whitening of the images' VLAD vectors. Every stage runs on `threads` threads
// (images spread over our threads, one BLAS / OpenCV thread each; vlfeat's k-means on as many OpenMP
// threads). Deterministic for a given seed: each image's sample comes from its own generator, seeded
// from (seed, image index).
TrainVocabularyResult train_vocabulary(const TrainVocabularyOptions& options);

}  // namespace vprbench::densevlad
