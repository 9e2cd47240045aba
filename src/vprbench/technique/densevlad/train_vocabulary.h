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
  std::uint32_t seed = 0;
  int kmeans_iterations = 100;
  DenseSiftOptions sift;
  int threads = 0;  // 0 = all cores
  bool show_progress = false;

  void check() const;  // throws vprbench::Error naming the option
};

struct TrainVocabularyResult {
  DenseVladModel model;
  std::size_t images = 0;
  std::size_t descriptors_sampled = 0;
  double kmeans_energy = 0;
  std::vector<std::string> notes;  // what the user should know (e.g. fewer PCA dims than asked)
};

// The images a training run reads: query/ then ref/ of each dataset, in integer order. Throws when a
// folder has neither.
std::vector<std::filesystem::path> training_images(const std::vector<std::filesystem::path>& datasets);

// Trains the words (k-means++ then Elkan k-means of vlfeat, seeded) on dense SIFT sampled evenly over the
// images, then the PCA-whitening of the images' VLAD vectors. Deterministic for a given seed: each
// image's sample comes from its own generator, seeded from (seed, image index).
TrainVocabularyResult train_vocabulary(const TrainVocabularyOptions& options);

}  // namespace vprbench::densevlad
