#include "vprbench/technique/descriptor_cache.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <set>

#include <nlohmann/json.hpp>

#include "vprbench/core/error.h"
#include "vprbench/core/file_names.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/npy.h"

namespace vprbench {
namespace {

using nlohmann::json;

constexpr int kCacheLayoutVersion = 1;
constexpr std::uint64_t kFnvOffset = 14695981039346656037ULL;
constexpr std::uint64_t kFnvPrime = 1099511628211ULL;

std::uint64_t cache_fnv1a(const void* data, std::size_t size, std::uint64_t hash = kFnvOffset) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= kFnvPrime;
  }
  return hash;
}

std::string cache_hex16(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

// numpy dtype of an OpenCV depth, and back.
std::string cache_descr_of_depth(int depth, const std::string& where) {
  switch (depth) {
    case CV_8U:
      return "|u1";
    case CV_8S:
      return "|i1";
    case CV_16U:
      return "<u2";
    case CV_16S:
      return "<i2";
    case CV_32S:
      return "<i4";
    case CV_32F:
      return "<f4";
    case CV_64F:
      return "<f8";
    default:
      throw Error(where + ": a descriptor of OpenCV depth " + std::to_string(depth) + " cannot be cached");
  }
}

int cache_depth_of_descr(const std::string& descr, const std::string& where) {
  static const std::map<std::string, int> depths = {{"|u1", CV_8U},  {"|i1", CV_8S},  {"<u2", CV_16U}, {"<i2", CV_16S},
                                                    {"<i4", CV_32S}, {"<f4", CV_32F}, {"<f8", CV_64F}};
  const auto it = depths.find(descr);
  if (it == depths.end()) throw Error(where + ": dtype " + descr + " is not one the cache writes");
  return it->second;
}

// A single-channel matrix as its bytes, row after row.
void cache_append_rows(std::string& bytes, const cv::Mat& mat) {
  const cv::Mat m = mat.isContinuous() ? mat : mat.clone();
  bytes.append(reinterpret_cast<const char*>(m.data), m.total() * m.elemSize());
}

void cache_write_array(const std::filesystem::path& file, const std::string& descr,
                       const std::vector<std::size_t>& shape, const std::string& payload) {
  std::string contents = npy_v1_header(descr, shape, file.string());
  contents += payload;
  write_file_atomically(file, contents);
}

std::string cache_int64_payload(const std::vector<std::int64_t>& values) {
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(std::int64_t));
}

std::vector<std::int64_t> cache_read_offsets(const std::filesystem::path& file, std::size_t images) {
  const NpyArray a = read_npy(file, false);
  if (a.shape.size() != 1 || a.shape[0] != images + 1)
    throw Error(file.string() + ": expected " + std::to_string(images + 1) + " row offsets");
  std::vector<std::int64_t> out(a.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = a.as_int64(i);
  return out;
}

json cache_read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot be read");
  try {
    return json::parse(in);
  } catch (const std::exception& e) {
    throw Error(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

std::string cache_unique_suffix() {
  static std::atomic<unsigned> counter{0};
  std::random_device device;
  const auto now = std::chrono::system_clock::now().time_since_epoch().count();
  return std::to_string(::getpid()) + "-" + cache_hex16(static_cast<std::uint64_t>(now) ^ device()).substr(8) + "-" +
         std::to_string(counter++);
}

}  // namespace

std::string image_fingerprint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot be read for its fingerprint");
  std::uint64_t hash = kFnvOffset;
  std::size_t bytes = 0;
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    hash = cache_fnv1a(buffer.data(), got, hash);
    bytes += got;
  }
  if (in.bad()) throw Error(file.string() + ": read error while taking its fingerprint");
  return "fnv1a64:" + cache_hex16(hash) + ":" + std::to_string(bytes);
}

std::string cache_key_name(const std::string& technique_name, const std::string& spec, const std::string& version) {
  std::string key = spec;
  key.append("\n").append(version).append("\n").append(std::to_string(kCacheLayoutVersion));
  return file_safe_name(technique_name) + "-" + cache_hex16(cache_fnv1a(key.data(), key.size()));
}

DescriptorCache::DescriptorCache(const std::filesystem::path& dir, const std::string& technique_name,
                                 const std::string& spec, const std::string& version)
    : folder_(dir / cache_key_name(technique_name, spec, version)), spec_(spec), version_(version) {
  const auto key_file = folder_ / "key.json";
  const json key = {{"spec", spec}, {"vprbench_version", version}, {"layout", kCacheLayoutVersion}};
  std::error_code ec;
  if (std::filesystem::exists(key_file, ec)) {
    const json found = cache_read_json(key_file);
    if (found != key)
      throw Error(key_file.string() + ": made for '" + found.value("spec", "?") + "' (vprbench " +
                  found.value("vprbench_version", "?") + "), not '" + spec + "' (vprbench " + version + ")");
  } else {
    write_file_atomically(key_file, key.dump(1) + "\n");
  }
  for (const auto& entry : std::filesystem::directory_iterator(folder_)) {
    const auto& path = entry.path();
    if (path.extension() == ".json" && path.filename() != "key.json" && !is_temporary_file(path)) read_index(path);
  }
}

void DescriptorCache::read_index(const std::filesystem::path& file) {
  const json index = cache_read_json(file);
  try {
    if (index.at("spec").get<std::string>() != spec_ || index.at("vprbench_version").get<std::string>() != version_)
      throw Error(file.string() + ": a chunk of another spec or version");
    const std::string chunk = file.stem().string();
    const auto& images = index.at("images");
    for (std::size_t i = 0; i < images.size(); ++i) {
      const auto& image = images[i];
      Location at{chunk, i, image.at("encode_s").get<double>(), image.at("decode_s").get<double>(),
                  image.value("damage", "")};
      where_.emplace(image.at("fingerprint").get<std::string>(), std::move(at));
    }
  } catch (const json::exception& e) {
    throw Error(file.string() + ": malformed chunk index (" + e.what() + ")");
  }
}

std::vector<CachedImage> DescriptorCache::load(const std::vector<std::string>& fingerprints) const {
  std::vector<CachedImage> out(fingerprints.size());
  // Group by chunk so that each chunk's arrays are read once and dropped before the next.
  std::map<std::string, std::vector<std::size_t>> by_chunk;
  for (std::size_t i = 0; i < fingerprints.size(); ++i) {
    const auto it = where_.find(fingerprints[i]);
    if (it == where_.end()) throw Error(folder_.string() + ": image " + fingerprints[i] + " is not in the cache");
    by_chunk[it->second.chunk].push_back(i);
  }
  for (const auto& [chunk, wanted] : by_chunk) {
    const auto base = folder_ / chunk;
    const json index = cache_read_json(base.string() + ".json");
    const std::size_t images = index.at("images").size();
    const auto values_file = std::filesystem::path(base.string() + ".values.npy");
    const NpyArray values = read_npy(values_file, false);
    if (values.shape.size() != 2) throw Error(values_file.string() + ": expected a 2-D array of descriptor rows");
    const int depth = cache_depth_of_descr(values.descr, values_file.string());
    const auto offsets = cache_read_offsets(base.string() + ".offsets.npy", images);
    const bool weighted = index.value("weights", false);
    NpyArray weights;
    std::vector<std::int64_t> weight_offsets;
    int weight_depth = CV_64F;
    if (weighted) {
      const auto weights_file = std::filesystem::path(base.string() + ".weights.npy");
      weights = read_npy(weights_file, false);
      weight_depth = cache_depth_of_descr(weights.descr, weights_file.string());
      weight_offsets = cache_read_offsets(base.string() + ".weight_offsets.npy", images);
    }
    const std::size_t cols = values.shape[1];
    const std::size_t row_bytes = cols * values.item_size;
    for (const std::size_t i : wanted) {
      const Location& at = where_.at(fingerprints[i]);
      const auto first = offsets[at.index], last = offsets[at.index + 1];
      if (first < 0 || last < first || static_cast<std::size_t>(last) > values.shape[0])
        throw Error(values_file.string() + ": row offsets out of range");
      CachedImage& image = out[i];
      image.descriptor.values = cv::Mat(static_cast<int>(last - first), static_cast<int>(cols), depth);
      std::memcpy(image.descriptor.values.data, values.data.data() + static_cast<std::size_t>(first) * row_bytes,
                  static_cast<std::size_t>(last - first) * row_bytes);
      if (weighted) {
        const auto w0 = weight_offsets[at.index], w1 = weight_offsets[at.index + 1];
        if (w0 < 0 || w1 < w0 || static_cast<std::size_t>(w1) > weights.size())
          throw Error(base.string() + ".weights.npy: offsets out of range");
        image.descriptor.weights = cv::Mat(1, static_cast<int>(w1 - w0), weight_depth);
        std::memcpy(image.descriptor.weights.data,
                    weights.data.data() + static_cast<std::size_t>(w0) * weights.item_size,
                    static_cast<std::size_t>(w1 - w0) * weights.item_size);
      }
      image.encode_s = at.encode_s;
      image.decode_s = at.decode_s;
      image.damage = at.damage;
    }
  }
  return out;
}

void DescriptorCache::write_chunk(const std::vector<CacheEntry>& entries, const std::string& producer) {
  if (entries.empty()) return;
  std::string chunk;
  {
    std::lock_guard lock(mutex_);
    chunk = producer + "-" + cache_unique_suffix() + "-" + std::to_string(written_++);
  }
  const auto base = (folder_ / chunk).string();
  const cv::Mat& first = entries.front().descriptor.values;
  const int depth = first.depth();
  const int cols = first.cols;
  const bool weighted = !entries.front().descriptor.weights.empty();
  std::string values, weights;
  std::vector<std::int64_t> offsets{0}, weight_offsets{0};
  int weight_depth = weighted ? entries.front().descriptor.weights.depth() : CV_64F;
  json images = json::array();
  for (const auto& entry : entries) {
    const cv::Mat& v = entry.descriptor.values;
    if (v.channels() != 1 || v.depth() != depth || v.cols != cols || v.dims != 2)
      throw Error(folder_.string() + ": descriptors of one technique differ in width or type; cannot cache them");
    cache_append_rows(values, v);
    offsets.push_back(offsets.back() + v.rows);
    if (weighted != !entry.descriptor.weights.empty() || (weighted && entry.descriptor.weights.depth() != weight_depth))
      throw Error(folder_.string() + ": some descriptors have weights and some not; cannot cache them");
    if (weighted) {
      cache_append_rows(weights, entry.descriptor.weights);
      weight_offsets.push_back(weight_offsets.back() + static_cast<std::int64_t>(entry.descriptor.weights.total()));
    }
    json image = {{"fingerprint", entry.fingerprint}, {"encode_s", entry.encode_s}, {"decode_s", entry.decode_s}};
    if (!entry.damage.empty()) image["damage"] = entry.damage;
    images.push_back(std::move(image));
  }
  cache_write_array(base + ".values.npy", cache_descr_of_depth(depth, folder_.string()),
                    {static_cast<std::size_t>(offsets.back()), static_cast<std::size_t>(cols)}, values);
  cache_write_array(base + ".offsets.npy", "<i8", {offsets.size()}, cache_int64_payload(offsets));
  if (weighted) {
    cache_write_array(base + ".weights.npy", cache_descr_of_depth(weight_depth, folder_.string()),
                      {static_cast<std::size_t>(weight_offsets.back())}, weights);
    cache_write_array(base + ".weight_offsets.npy", "<i8", {weight_offsets.size()},
                      cache_int64_payload(weight_offsets));
  }
  const json index = {{"spec", spec_},
                      {"vprbench_version", version_},
                      {"layout", kCacheLayoutVersion},
                      {"weights", weighted},
                      {"images", std::move(images)}};
  // The index is the commit: written last, so a chunk killed before it is ignored.
  write_file_atomically(base + ".json", index.dump() + "\n");
  std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < entries.size(); ++i)
    where_.emplace(entries[i].fingerprint,
                   Location{chunk, i, entries[i].encode_s, entries[i].decode_s, entries[i].damage});
}

std::pair<std::size_t, std::size_t> shard_range(std::size_t index, std::size_t count, std::size_t total) {
  return {index * total / count, (index + 1) * total / count};
}

namespace {

std::string shard_file_name(const std::string& dataset, std::size_t index, std::size_t count) {
  return file_safe_name(dataset) + "." + std::to_string(index) + "-of-" + std::to_string(count) + ".json";
}

ShardMarker read_shard_marker(const std::filesystem::path& file) {
  const json j = cache_read_json(file);
  try {
    ShardMarker m;
    m.spec = j.at("spec").get<std::string>();
    m.version = j.at("vprbench_version").get<std::string>();
    m.dataset = j.at("dataset").get<std::string>();
    m.index = j.at("shard").get<std::size_t>();
    m.count = j.at("shards").get<std::size_t>();
    m.total = j.at("images_total").get<std::size_t>();
    m.begin = j.at("begin").get<std::size_t>();
    m.end = j.at("end").get<std::size_t>();
    m.fingerprints = j.at("fingerprints").get<std::vector<std::string>>();
    return m;
  } catch (const json::exception& e) {
    throw Error(file.string() + ": malformed shard marker (" + e.what() + ")");
  }
}

}  // namespace

void write_shard_marker(const std::filesystem::path& key_folder, const ShardMarker& marker) {
  const json j = {{"spec", marker.spec},
                  {"vprbench_version", marker.version},
                  {"dataset", marker.dataset},
                  {"shard", marker.index},
                  {"shards", marker.count},
                  {"images_total", marker.total},
                  {"begin", marker.begin},
                  {"end", marker.end},
                  {"fingerprints", marker.fingerprints}};
  write_file_atomically(key_folder / "shards" / shard_file_name(marker.dataset, marker.index, marker.count),
                        j.dump(1) + "\n");
}

void check_cache_shards(const std::filesystem::path& dir, const std::filesystem::path& key_folder,
                        const std::string& spec, const std::string& version, const std::string& dataset,
                        const std::vector<std::string>& fingerprints) {
  std::error_code ec;
  const std::string prefix = file_safe_name(dataset) + ".";
  std::vector<std::pair<std::filesystem::path, ShardMarker>> ours, others;
  for (const auto& key : std::filesystem::directory_iterator(dir, ec)) {
    const auto shards = key.path() / "shards";
    if (!std::filesystem::is_directory(shards, ec)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(shards)) {
      const auto name = entry.path().filename().string();
      if (name.rfind(prefix, 0) != 0 || entry.path().extension() != ".json" || is_temporary_file(entry.path()))
        continue;
      ShardMarker m = read_shard_marker(entry.path());
      if (m.dataset != dataset) continue;
      const bool same_key = std::filesystem::equivalent(key.path(), key_folder, ec);
      (same_key && m.spec == spec && m.version == version ? ours : others).emplace_back(entry.path(), std::move(m));
    }
  }
  if (ours.empty() && others.empty()) return;  // not a sharded cache of this dataset: eval encodes what it lacks
  std::string problems;
  auto add = [&](const std::string& text) { problems += (problems.empty() ? "" : "; ") + text; };
  if (ours.empty()) {
    std::set<std::string> made;
    for (const auto& [file, m] : others) made.insert("'" + m.spec + "' (vprbench " + m.version + ")");
    std::string list;
    for (const auto& s : made) list += (list.empty() ? "" : ", ") + s;
    throw Error(dir.string() + ": no shards of '" + spec + "' (vprbench " + version + ") for dataset " + dataset +
                "; its shards were encoded with " + list);
  }
  const std::size_t count = ours.front().second.count;
  std::vector<bool> present(count, false);
  for (const auto& [file, m] : ours) {
    if (m.count != count) {
      add(file.filename().string() + " is one of " + std::to_string(m.count) + " shards, not " + std::to_string(count));
      continue;
    }
    if (m.index >= count) continue;
    present[m.index] = true;
    const auto [begin, end] = shard_range(m.index, count, fingerprints.size());
    if (m.total != fingerprints.size() || m.begin != begin || m.end != end || m.fingerprints.size() != end - begin) {
      add("shard " + std::to_string(m.index) + "/" + std::to_string(count) + " was made for " +
          std::to_string(m.total) + " images, the dataset has " + std::to_string(fingerprints.size()));
      continue;
    }
    for (std::size_t i = begin; i < end; ++i)
      if (m.fingerprints[i - begin] != fingerprints[i]) {
        add("shard " + std::to_string(m.index) + "/" + std::to_string(count) + " image " + std::to_string(i) +
            " has another content now (" + file.filename().string() + ")");
        break;
      }
  }
  std::string missing;
  for (std::size_t i = 0; i < count; ++i)
    if (!present[i]) missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(count);
  if (!missing.empty()) add("missing shards " + missing);
  if (!problems.empty())
    throw Error(key_folder.string() + ": the shards of dataset " + dataset + " do not cover this eval: " + problems);
}

}  // namespace vprbench
