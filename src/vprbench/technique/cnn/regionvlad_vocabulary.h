#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vprbench::cnn {

// Training a regionvlad vocabulary: the technique's own network, pre-processing and region extraction
// (taken from a regionvlad spec) run on every image of some dataset folders, then k-means of the regions'
// descriptors. The result is the .npy the technique reads with `vocabulary=`.
struct RegionVladVocabularyOptions {
  std::vector<std::filesystem::path> datasets;  // VPR-Bench folders: every image of query/ and ref/ is used
  std::string technique = "regionvlad";         // spec whose model/config/mean/layer/regions/backend to use
  int words = 256;                              // K
  std::uint32_t seed = 0;                       // region sampling and k-means++ seeding
  long max_regions = 200000;                    // regions sampled for k-means, all images together (0 = all)
  int max_iterations = 300;                     // Lloyd iterations (stops earlier when no region moves)
  bool show_progress = false;

  void check() const;  // throws vprbench::Error naming the option
};

struct RegionVladVocabularyResult {
  cv::Mat centers;  // words x dims float32
  std::size_t images = 0;
  std::size_t regions_found = 0;  // real regions over all images (padding rows of regionvlad_rois excluded)
  std::size_t regions_used = 0;   // after sampling down to max_regions
  int iterations = 0;
  bool converged = false;  // the last iteration moved no region
  std::vector<std::string> notes;
};

// Deterministic k-means of the rows of `points` (N x D float32): k-means++ seeding from std::mt19937(seed),
// then Lloyd's iterations in double precision until no point changes word (or `max_iterations`). An empty
// word is re-seeded with the point farthest from its word. On return each center is the mean of the points
// nearest to it (when `converged`). Throws vprbench::Error when there are fewer distinct points than words.
cv::Mat kmeans_lloyd(const cv::Mat& points, int words, std::uint32_t seed, int max_iterations, int* iterations,
                     bool* converged);

RegionVladVocabularyResult train_regionvlad_vocabulary(const RegionVladVocabularyOptions& options);

// Writes the centers as the technique reads them: float32 .npy of shape (words, dims).
void write_regionvlad_vocabulary(const std::filesystem::path& file, const cv::Mat& centers);

}  // namespace vprbench::cnn
