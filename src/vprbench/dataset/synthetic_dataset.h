#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vprbench {

// A small synthetic place-recognition dataset, generated deterministically: one long procedurally
// textured panorama (a "route" of building-like blocks, windows, discs and stripes), traversed twice.
// The reference traversal sees frame i as the window at x = i * stride; the query traversal sees the
// same places with a lateral shift (the window moved sideways and up) and an illumination change
// (gain, gamma, a brightness ramp across the image, sensor noise). Ground truth: query i matches refs
// i - tolerance .. i + tolerance. Used by `vprbench demo` and by tests that need images without shared/.
struct SyntheticDatasetOptions {
  int frames = 40;  // places per traversal
  int width = 256;  // frame size in px
  int height = 192;
  int stride = 96;          // px of panorama between consecutive places
  int lateral_shift_x = 8;  // query window offset along the route, px (less than stride / 2)
  int lateral_shift_y = 4;  // query window offset across it, px
  double gain = 0.6;        // query illumination: out = 255 * gain * (in / 255)^gamma + ramp + noise
  double gamma = 1.3;
  double ramp = 40.0;  // brightness added at the right edge, falling linearly to -ramp/2 at the left
  double noise_sigma = 1.5;
  int tolerance = 1;  // ground truth: +- this many frames
  std::uint32_t seed = 1;

  void check() const;  // throws vprbench::Error naming the bad value
};

struct SyntheticTraversals {
  std::vector<cv::Mat> query, ref;  // 8-bit BGR frames
};

// Renders both traversals in memory; the same options give the same pixels.
SyntheticTraversals render_synthetic_traversals(const SyntheticDatasetOptions& options);

// The ground truth as ground_truth.csv text (header `query,refs`, refs space-separated).
std::string synthetic_ground_truth_csv(const SyntheticDatasetOptions& options);

// Writes the dataset in the VPR-Bench template: dir/query/<i>.png, dir/ref/<i>.png, dir/ground_truth.csv.
// Creates dir; refuses to write into a folder that already holds query/ or ref/ (no stale mixtures).
// Throws vprbench::Error naming the path on failure.
void write_synthetic_dataset(const std::filesystem::path& dir, const SyntheticDatasetOptions& options);

}  // namespace vprbench
