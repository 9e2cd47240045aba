#pragma once
// `vprbench encode`: descriptors into the cache, one shard of a dataset at a time (a cluster's array job), or of a
// list of images into one (N, D) float32 .npy (docs/cache.md).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/dataset/dataset.h"
#include "vprbench/io/image_io.h"

namespace vprbench {

struct EncodeShardOptions {
  std::filesystem::path dataset;
  DatasetLoadOptions dataset_options;
  std::string technique;  // spec
  std::filesystem::path cache_dir;
  std::size_t shard = 0, shards = 1;  // --shard i/N, 0 <= i < N
  int threads = 0;
  bool show_progress = false;
  ImageReadOptions images;
};

struct EncodeShardSummary {
  std::size_t images = 0, encoded = 0, from_cache = 0;
  std::filesystem::path marker;  // the shard's completion marker
};

// Encodes images [i*T/N, (i+1)*T/N) of the dataset's queries then refs into the cache (resuming what a killed
// run left), then writes the shard's marker. Throws vprbench::Error naming the option or file.
EncodeShardSummary encode_shard(const EncodeShardOptions& options);

// "i/N" -> {i, N}; throws vprbench::Error naming --shard.
std::pair<std::size_t, std::size_t> parse_shard(const std::string& text);

struct EncodeListOptions {
  std::string technique;
  std::vector<std::filesystem::path> images;
  std::filesystem::path out;  // OUT.npy
  int threads = 0;
  bool show_progress = false;
  ImageReadOptions image_options;
};

// Writes an (N, D) float32 .npy of the images' descriptors, in the given order. Refuses a technique whose
// descriptor is not one row (CoHOG), or that has no images, in one line.
void encode_image_list(const EncodeListOptions& options);

// The paths of an --image-list file: one a line, blank lines and lines starting with '#' skipped; relative paths
// are taken from the list's folder.
std::vector<std::filesystem::path> read_image_list(const std::filesystem::path& file);

}  // namespace vprbench
