#pragma once
// The descriptor cache of `--cache DIR` (docs/cache.md): descriptors of images already encoded, so that a rerun
// with another metric, protocol or search never re-encodes, a killed encode resumes, and a cluster encodes a
// dataset in shards (`vprbench encode --shard i/N`).
//
// DIR/<key>/ holds one technique at one vprbench version: key.json (spec, version, layout) and chunks. A chunk is
// up to kCacheChunkImages images written together: <chunk>.values.npy (all rows of its descriptors, stacked),
// <chunk>.offsets.npy (int64, N+1 row offsets), <chunk>.weights.npy and <chunk>.weight_offsets.npy (only when
// the technique has per-row weights, CoHOG), and <chunk>.json, written last: the commit that names each image's
// fingerprint, encode and decode time and damage. A chunk without its .json does not count (a killed writer).
// Images are found by their content fingerprint, so any order, any dataset holding the same file, hits.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/technique/image_technique.h"

namespace vprbench {

// Images per chunk: what a killed run loses at most, per writer.
inline constexpr std::size_t kCacheChunkImages = 64;

// "fnv1a64:<16 hex>:<bytes>": FNV-1a 64 of the file's bytes and their count. Throws vprbench::Error naming the
// file when it cannot be read.
std::string image_fingerprint(const std::filesystem::path& file);

// The name of the key folder of one technique spec at this vprbench version ("hog-<16 hex>").
std::string cache_key_name(const std::string& technique_name, const std::string& spec, const std::string& version);

// One image's cached entry.
struct CachedImage {
  Descriptor descriptor;
  double encode_s = 0;  // as measured when it was encoded (one thread, decode excluded)
  double decode_s = 0;
  std::string damage;
};

// What a chunk writer hands over per image.
struct CacheEntry {
  std::string fingerprint;
  Descriptor descriptor;
  double encode_s = 0, decode_s = 0;
  std::string damage;
};

// One key folder, read at open and appended by `write_chunk`. Thread-safe for write_chunk (one writer thread
// per process is what encode_stage uses); several processes may write one folder at once (unique chunk names,
// atomic renames).
class DescriptorCache {
 public:
  // Opens (creating it) DIR/<key>/ for `spec`; reads every committed chunk's index. Throws vprbench::Error naming
  // the file when key.json says another spec or version (a hash clash) or a chunk's index is malformed.
  DescriptorCache(const std::filesystem::path& dir, const std::string& technique_name, const std::string& spec,
                  const std::string& version);

  const std::filesystem::path& folder() const { return folder_; }
  bool contains(const std::string& fingerprint) const { return where_.count(fingerprint) > 0; }
  std::size_t size() const { return where_.size(); }
  // The descriptors and times of cached images, in the order asked (each chunk is read once). Throws
  // vprbench::Error naming the chunk file when one is missing or malformed, or a fingerprint is not cached.
  std::vector<CachedImage> load(const std::vector<std::string>& fingerprints) const;
  // Writes one chunk (npy files first, then its index as the commit). `producer` names the writer in the chunk
  // name ("eval", "shard-2-of-8").
  void write_chunk(const std::vector<CacheEntry>& entries, const std::string& producer);

 private:
  struct Location {
    std::string chunk;  // file stem
    std::size_t index = 0;
    double encode_s = 0, decode_s = 0;
    std::string damage;
  };
  void read_index(const std::filesystem::path& file);

  std::filesystem::path folder_;
  std::string spec_, version_;
  std::map<std::string, Location> where_;
  std::mutex mutex_;
  std::size_t written_ = 0;
};

// A shard's completion marker: DIR/<key>/shards/<dataset>.<i>-of-<N>.json, written by `vprbench encode --shard
// i/N` after its last chunk, with the fingerprints of its images (queries then refs, images [i*T/N, (i+1)*T/N)).
struct ShardMarker {
  std::string spec, version, dataset;
  std::size_t index = 0, count = 1, total = 0, begin = 0, end = 0;
  std::vector<std::string> fingerprints;
};

// The range of images of shard i of N over `total` images.
std::pair<std::size_t, std::size_t> shard_range(std::size_t index, std::size_t count, std::size_t total);
void write_shard_marker(const std::filesystem::path& key_folder, const ShardMarker& marker);

// Before an eval reads a sharded cache: when DIR holds shard markers of `dataset` (for any technique), those of
// this key must form a complete set 0..N-1 made from these images (`fingerprints`, queries then refs). Throws
// vprbench::Error, one line naming the missing shards, the mismatched ones (another spec, version or image
// content) and the cache folder. Nothing is checked when DIR holds no shard of `dataset`.
void check_cache_shards(const std::filesystem::path& dir, const std::filesystem::path& key_folder,
                        const std::string& spec, const std::string& version, const std::string& dataset,
                        const std::vector<std::string>& fingerprints);

}  // namespace vprbench
