#pragma once
// `vprbench make-dataset variations`: a deterministic variation-quantified set made from two photographs of
// a real dataset (docs/invariance.md, "Making a variation-quantified set"). Place A (the keyframe's place) and place B
// (a different place) are two reference images of the source; every image of the set is one of them under an exactly
// stated camera pose and illumination, listed in variations.csv.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "vprbench/dataset/variations/camera_model.h"
#include "vprbench/dataset/variations/illumination.h"
#include "vprbench/dataset/variations/variation_plan.h"

namespace vprbench {

struct MakeVariationsOptions {
  std::filesystem::path from;  // a dataset folder (any layout load_dataset reads, with reference images)
  std::filesystem::path out;   // new or empty; an earlier set (with variations.csv) only with `force`
  long long place_a = -1;      // reference index of place A (-1: R / 4)
  long long place_b = -1;      // reference index of place B (-1: 3 R / 4)
  int width = 0, height = 0;   // resize both photographs to this first (0: place A's size; B is resized to it)
  std::string name;            // the set's name (empty: "<source folder>-variations")
  std::uint64_t seed = 1;      // the noise's seed
  VariationPlanOptions plan;   // plan.scene_depth_m is taken from `camera`
  CameraModel camera;
  SurfaceModel surface;
  bool force = false;
  int threads = 0;  // 0 = all cores
  bool show_progress = false;
};

struct MakeVariationsSummary {
  std::filesystem::path out;
  std::string name;
  std::size_t images = 0;
  std::size_t place_a = 0, place_b = 0;
  std::filesystem::path image_a, image_b;
  int width = 0, height = 0;
};

// Plans, renders and writes the set: into a hidden folder beside `out`, moved into place once complete
// (replacing an earlier set with `force`). Throws vprbench::Error, one line naming the option, file or
// folder: a source that is not a dataset or has fewer than 2 reference images, places out of range or
// equal, an `out` that is not empty (without force, or not an earlier set), a bad option.
MakeVariationsSummary make_variations(const MakeVariationsOptions& options);

// Encodes an image for `file`'s extension with fixed parameters, so that the same pixels give the same
// bytes: PNG at compression level 3, BMP, JPEG at quality 95. Throws naming the file.
std::string encode_variation_image(const cv::Mat& bgr, const std::string& file);

}  // namespace vprbench
