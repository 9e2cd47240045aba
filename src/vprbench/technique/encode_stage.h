#pragma once
// The encoding half of an image technique's evaluation: decode -> encode -> write, on all cores, with memory
// bounded by the number of workers (each holds one decoded image, or one batch of them for a technique that encodes
// in batches: ImageTechnique::encode_batch_size; a bounded queue carries descriptors to the
// writer, which fills the output and, with a cache, writes chunks), and the descriptor cache (descriptor_cache.h)
// consulted first. ImageTechnique::evaluate and `vprbench encode` both run it.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/technique/image_technique.h"

namespace vprbench {

struct EncodeStageOptions {
  int threads = 0;  // 0 = all cores
  bool show_progress = false;
  ImageReadOptions images;
  std::filesystem::path cache_dir;        // empty = no cache
  std::string producer = "eval";          // names the chunks this run writes
  bool keep_descriptors = true;           // false: only write the cache (vprbench encode), nothing kept in memory
  std::string label;                      // the progress line's label ("hog: encoding")
  std::vector<std::string> fingerprints;  // of `paths`, when the caller has them already (else taken here)
};

// Per image, in the order of `paths`.
struct EncodedImages {
  std::vector<Descriptor> descriptors;     // empty when !keep_descriptors
  std::vector<double> decode_s, encode_s;  // cached images: as measured when they were encoded
  std::vector<std::string> damage;         // why an image decoded anyway is not whole; "" when whole
  std::vector<std::string> fingerprints;   // with a cache only
  double encode_wall_s = 0;                // wall time of this stage
  std::size_t encoded = 0;                 // images decoded and encoded now
  std::size_t from_cache = 0;              // images read from the cache
  std::size_t duplicates = 0;              // with a cache: copies of an image encoded now (same content), not encoded
  std::filesystem::path cache_folder;      // DIR/<key>, with a cache
  std::size_t batch_size = 1;              // the technique's encode_batch_size(): 1 = encode() per image
  std::size_t batches = 0;                 // encode (batch_size 1) or encode_batch calls made now
};

// Decodes and encodes every image of `paths` (each on one thread, the libraries single-threaded, so that each
// encode timer is the paper's single-thread t_e), reusing and filling the cache of options.cache_dir. A technique
// whose encode_batch_size() is N > 1 gets batches of up to N consecutive images still to encode, one encode_batch
// call each, and each image's encode_s is its batch's time divided by the batch's size. Throws vprbench::Error (one
// line naming the file) for an unreadable image, a batch answered with another number of descriptors, or a cache
// problem.
EncodedImages encode_images(const ImageTechnique& technique, const std::vector<std::filesystem::path>& paths,
                            const EncodeStageOptions& options);

// The fingerprints of `paths` (descriptor_cache.h's image_fingerprint), on `threads` threads.
std::vector<std::string> image_fingerprints(const std::vector<std::filesystem::path>& paths, int threads);

// What ImageTechnique::evaluate takes from the encode stage: the descriptors of a dataset's queries and refs,
// with the figures and notes the run's record gets.
struct EncodedDataset {
  std::vector<Descriptor> queries, refs;
  TechniqueTiming timing;          // encode_s_per_image, decode_s_per_image, encode_wall_s, source
  std::vector<std::string> notes;  // damaged images, descriptors read from the cache
};

// Encodes a dataset's images, queries then refs, through the cache of context.cache_dir: when that cache holds
// shards of this dataset (vprbench encode --shard), they must be complete and match (check_cache_shards).
EncodedDataset encode_dataset(const ImageTechnique& technique, const Dataset& dataset, const RunContext& context);

}  // namespace vprbench
