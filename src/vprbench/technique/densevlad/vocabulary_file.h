#pragma once
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "vprbench/technique/densevlad/dense_sift.h"
#include "vprbench/technique/densevlad/pca_whitening.h"

namespace vprbench::densevlad {

// Everything DenseVLAD learns from training images: the dense-SIFT settings it was trained with, the
// visual words and the PCA-whitening of the VLAD vectors. Written by `vprbench train-vocabulary`, named
// by `densevlad:vocabulary=FILE`. Format: docs/densevlad.md ("Vocabulary file").
struct DenseVladModel {
  DenseSiftOptions sift;
  cv::Mat centroids;       // K x 128 CV_32F
  PcaWhitening whitening;  // input K*128, output P (may be empty: no whitening)
  std::string provenance;  // JSON text: datasets, seed, counts, tool version (informative only)

  int words() const { return centroids.rows; }
  int vlad_dims() const { return centroids.rows * centroids.cols; }
  int output_dims() const { return whitening.empty() ? vlad_dims() : whitening.output_dims(); }
};

inline constexpr char kVocabularyMagic[8] = {'V', 'P', 'R', 'B', 'D', 'V', 'L', 'D'};
inline constexpr unsigned kVocabularyVersion = 1;

// Serialises a model (little-endian, checksummed); `model_bytes` is what `write_vocabulary` writes.
std::string model_bytes(const DenseVladModel& model);
// Writes through a temporary name (never a half-written file). Throws vprbench::Error naming the file.
void write_vocabulary(const std::filesystem::path& file, const DenseVladModel& model);
// Reads and checks a vocabulary file: magic, version, sizes, exact length, checksum, finite values.
// Throws vprbench::Error "<file>: <problem>" on anything wrong.
DenseVladModel read_vocabulary(const std::filesystem::path& file);
DenseVladModel parse_vocabulary(const std::string& bytes, const std::string& file_name);

}  // namespace vprbench::densevlad
