#include "vprbench/technique/encode_stage.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <numeric>
#include <thread>

#include "vprbench/core/error.h"
#include "vprbench/core/parallel.h"
#include "vprbench/core/progress.h"
#include "vprbench/core/version.h"
#include "vprbench/io/image_io.h"
#include "vprbench/technique/descriptor_cache.h"

namespace vprbench {
namespace {

using EncodeClock = std::chrono::steady_clock;

double encode_seconds_since(EncodeClock::time_point start) {
  return std::chrono::duration<double>(EncodeClock::now() - start).count();
}

// One encoded image on its way from a worker to the writer.
struct EncodedItem {
  std::size_t index = 0;
  Descriptor descriptor;
  double decode_s = 0, encode_s = 0;
  std::string damage;
};

// A queue of at most `capacity` items: a worker waits while the writer is behind, so that neither descriptors
// nor decoded images pile up. close() wakes everyone (the writer failed, or the workers are done).
class BoundedEncodeQueue {
 public:
  explicit BoundedEncodeQueue(std::size_t capacity) : capacity_(capacity) {}
  // False when the queue was closed (the writer stopped): the worker gives up.
  bool push(EncodedItem item) {
    std::unique_lock lock(mutex_);
    not_full_.wait(lock, [&] { return closed_ || items_.size() < capacity_; });
    if (closed_) return false;
    items_.push_back(std::move(item));
    not_empty_.notify_one();
    return true;
  }
  // Empty when the queue is closed and drained.
  std::optional<EncodedItem> pop() {
    std::unique_lock lock(mutex_);
    not_empty_.wait(lock, [&] { return closed_ || !items_.empty(); });
    if (items_.empty()) return std::nullopt;
    EncodedItem item = std::move(items_.front());
    items_.pop_front();
    not_full_.notify_one();
    return item;
  }
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    not_full_.notify_all();
    not_empty_.notify_all();
  }

 private:
  std::size_t capacity_;
  std::deque<EncodedItem> items_;
  bool closed_ = false;
  std::mutex mutex_;
  std::condition_variable not_full_, not_empty_;
};

// "2 damaged images decoded anyway (--allow-damaged-images): FILE (why), FILE (why)", naming the first
// few; nothing when every image was whole.
std::optional<std::string> encode_damaged_images_note(const std::vector<std::string>& damage,
                                                      const std::vector<std::filesystem::path>& paths) {
  constexpr std::size_t kNamed = 3;
  std::size_t count = 0;
  std::string named;
  for (std::size_t i = 0; i < damage.size(); ++i) {
    if (damage[i].empty()) continue;
    if (++count <= kNamed) named += (count > 1 ? ", " : "") + paths[i].string() + " (" + damage[i] + ")";
  }
  if (count == 0) return std::nullopt;
  if (count > kNamed) named += ", and " + std::to_string(count - kNamed) + " more";
  return std::to_string(count) + (count == 1 ? " damaged image" : " damaged images") +
         " decoded anyway (--allow-damaged-images): " + named;
}

}  // namespace

std::vector<std::string> image_fingerprints(const std::vector<std::filesystem::path>& paths, int threads) {
  std::vector<std::string> out(paths.size());
  parallel_for_index(paths.size(), resolve_threads(threads),
                     [&](std::size_t i) { out[i] = image_fingerprint(paths[i]); });
  return out;
}

EncodedImages encode_images(const ImageTechnique& technique, const std::vector<std::filesystem::path>& paths,
                            const EncodeStageOptions& options) {
  const auto wall0 = EncodeClock::now();
  const std::size_t total = paths.size();
  const int threads = resolve_threads(options.threads);
  EncodedImages out;
  if (options.keep_descriptors) out.descriptors.resize(total);
  out.decode_s.assign(total, 0.0);
  out.encode_s.assign(total, 0.0);
  out.damage.assign(total, "");

  std::optional<DescriptorCache> cache;
  std::vector<std::size_t> todo;
  // With a cache, images are content-addressed: a file present twice (a query that is also a ref) is encoded once
  // and its descriptor, encode and decode time go to every copy, so that a rerun reads back the same figures.
  std::vector<std::pair<std::size_t, std::size_t>> copies;  // (copy, first) among the images encoded now
  if (!options.cache_dir.empty()) {
    cache.emplace(options.cache_dir, technique.name(), technique.spec(), kVersion);
    out.cache_folder = cache->folder();
    out.fingerprints = options.fingerprints.size() == total ? options.fingerprints : image_fingerprints(paths, threads);
    std::vector<std::string> hits;
    std::vector<std::size_t> hit_index;
    std::map<std::string, std::size_t> first_of;
    for (std::size_t i = 0; i < total; ++i) {
      if (cache->contains(out.fingerprints[i])) {
        hits.push_back(out.fingerprints[i]);
        hit_index.push_back(i);
      } else if (const auto [it, fresh] = first_of.emplace(out.fingerprints[i], i); fresh) {
        todo.push_back(i);
      } else {
        copies.emplace_back(i, it->second);
      }
    }
    out.from_cache = hits.size();
    if (options.keep_descriptors) {
      auto loaded = cache->load(hits);
      for (std::size_t k = 0; k < hits.size(); ++k) {
        const std::size_t i = hit_index[k];
        out.descriptors[i] = std::move(loaded[k].descriptor);
        out.encode_s[i] = loaded[k].encode_s;
        out.decode_s[i] = loaded[k].decode_s;
        out.damage[i] = std::move(loaded[k].damage);
      }
    }
  } else {
    todo.resize(total);
    std::iota(todo.begin(), todo.end(), std::size_t{0});
  }

  // An image a worker is decoding or encoding is the only pixel data in memory: at most `threads` images (threads
  // x batch for a technique that encodes in batches).
  const std::size_t batch = std::max<std::size_t>(1, technique.encode_batch_size());
  out.batch_size = batch;
  out.batches = batch == 1 ? todo.size() : (todo.size() + batch - 1) / batch;
  ScopedLibraryThreads single(1, 1);
  Progress progress(options.label.empty() ? technique.name() + ": encoding" : options.label, "images", todo.size(),
                    ProgressStyle::for_stderr(options.show_progress));
  BoundedEncodeQueue queue(2 * static_cast<std::size_t>(threads));
  std::exception_ptr writer_error;
  std::thread writer([&] {
    try {
      std::vector<CacheEntry> chunk;
      while (auto item = queue.pop()) {
        const std::size_t i = item->index;
        out.decode_s[i] = item->decode_s;
        out.encode_s[i] = item->encode_s;
        out.damage[i] = item->damage;
        if (cache) {
          chunk.push_back({out.fingerprints[i],
                           options.keep_descriptors ? item->descriptor : std::move(item->descriptor), item->encode_s,
                           item->decode_s, item->damage});
          if (chunk.size() >= kCacheChunkImages) {
            cache->write_chunk(chunk, options.producer);
            chunk.clear();
          }
        }
        if (options.keep_descriptors) out.descriptors[i] = std::move(item->descriptor);
        progress.advance();
      }
      if (cache) cache->write_chunk(chunk, options.producer);
    } catch (...) {
      writer_error = std::current_exception();
      queue.close();
    }
  });
  std::exception_ptr worker_error;
  try {
    if (batch == 1) {
      parallel_for_index(todo.size(), threads, [&](std::size_t k) {
        const std::size_t i = todo[k];
        EncodedItem item;
        item.index = i;
        {
          const auto t0 = EncodeClock::now();
          DecodedImage image = read_image(paths[i], options.images);
          item.decode_s = encode_seconds_since(t0);
          item.damage = std::move(image.damage);
          const auto t1 = EncodeClock::now();
          item.descriptor = technique.encode(image.bgr);
          item.encode_s = encode_seconds_since(t1);
        }  // the decoded pixels are released here, before the queue
        if (!queue.push(std::move(item))) throw Error("the descriptor writer stopped");
      });
    } else {
      // A worker decodes one batch of consecutive images still to encode (each decode timed alone), encodes them
      // in one encode_batch call, and gives each image the call's time divided by the batch's size: t_e stays per
      // image. At most threads x batch decoded images are in memory.
      parallel_for_index(out.batches, threads, [&](std::size_t b) {
        const std::size_t first = b * batch, count = std::min(todo.size(), first + batch) - first;
        std::vector<EncodedItem> items(count);
        {
          std::vector<cv::Mat> images;
          images.reserve(count);
          for (std::size_t j = 0; j < count; ++j) {
            items[j].index = todo[first + j];
            const auto t0 = EncodeClock::now();
            DecodedImage image = read_image(paths[items[j].index], options.images);
            items[j].decode_s = encode_seconds_since(t0);
            items[j].damage = std::move(image.damage);
            images.push_back(std::move(image.bgr));
          }
          const auto t1 = EncodeClock::now();
          std::vector<Descriptor> descriptors = technique.encode_batch(images);
          const double per_image_s = encode_seconds_since(t1) / static_cast<double>(count);
          if (descriptors.size() != count)
            throw Error(std::string(technique.name())
                            .append(": encode_batch gave ")
                            .append(std::to_string(descriptors.size()))
                            .append(" descriptors for a batch of ")
                            .append(std::to_string(count))
                            .append(" images"));
          for (std::size_t j = 0; j < count; ++j) {
            items[j].descriptor = std::move(descriptors[j]);
            items[j].encode_s = per_image_s;
          }
        }  // the decoded pixels are released here, before the queue
        for (EncodedItem& item : items)
          if (!queue.push(std::move(item))) throw Error("the descriptor writer stopped");
      });
    }
  } catch (...) {
    worker_error = std::current_exception();
  }
  queue.close();
  writer.join();
  if (writer_error) std::rethrow_exception(writer_error);
  if (worker_error) std::rethrow_exception(worker_error);
  if (!todo.empty()) progress.finish();  // nothing to say when every image came from the cache
  for (const auto& [copy, first] : copies) {
    if (options.keep_descriptors) out.descriptors[copy] = out.descriptors[first];
    out.encode_s[copy] = out.encode_s[first];
    out.decode_s[copy] = out.decode_s[first];
    out.damage[copy] = out.damage[first];
  }
  out.encoded = todo.size();
  out.duplicates = copies.size();
  out.encode_wall_s = encode_seconds_since(wall0);
  return out;
}

EncodedDataset encode_dataset(const ImageTechnique& technique, const Dataset& dataset, const RunContext& context) {
  const std::size_t num_queries = dataset.query_images.size();
  std::vector<std::filesystem::path> paths = dataset.query_images;
  paths.insert(paths.end(), dataset.ref_images.begin(), dataset.ref_images.end());

  EncodeStageOptions options;
  options.threads = context.threads;
  options.show_progress = context.show_progress;
  options.images = context.images;
  options.cache_dir = context.cache_dir;
  if (!context.cache_dir.empty()) {
    // A sharded cache (vprbench encode --shard) must be whole before an eval reads it.
    const std::filesystem::path key_folder =
        context.cache_dir / cache_key_name(technique.name(), technique.spec(), kVersion);
    std::filesystem::create_directories(key_folder);
    options.fingerprints = image_fingerprints(paths, context.threads);
    check_cache_shards(context.cache_dir, key_folder, technique.spec(), kVersion, dataset.name, options.fingerprints);
  }
  EncodedImages images = encode_images(technique, paths, options);

  EncodedDataset out;
  if (auto note = encode_damaged_images_note(images.damage, paths)) {
    std::fprintf(stderr, "vprbench: warning: %s on %s: %s\n", technique.name().c_str(), dataset.name.c_str(),
                 note->c_str());
    out.notes.push_back(std::move(*note));
  }
  if (!context.cache_dir.empty()) {
    const std::string duplicates =
        images.duplicates
            ? std::string(", ").append(std::to_string(images.duplicates)).append(" copies of other images")
            : std::string();
    std::fprintf(stderr, "vprbench: %s on %s: %zu images encoded, %zu read from the cache %s%s\n",
                 technique.name().c_str(), dataset.name.c_str(), images.encoded, images.from_cache,
                 images.cache_folder.c_str(), duplicates.c_str());
    if (images.from_cache > 0)
      out.notes.push_back("descriptor cache " + images.cache_folder.string() + ": " +
                          std::to_string(images.from_cache) + " of " + std::to_string(paths.size()) +
                          " images read from it, " + std::to_string(images.encoded) +
                          " encoded now; t_e and the decode time are those measured when each image was encoded, "
                          "and the encode wall time is this run's (cache reads included)");
  }
  const double query_encode_sum =
      std::accumulate(images.encode_s.begin(), images.encode_s.begin() + static_cast<long>(num_queries), 0.0);
  out.timing.encode_s_per_image = query_encode_sum / static_cast<double>(num_queries);
  out.timing.decode_s_per_image =
      std::accumulate(images.decode_s.begin(), images.decode_s.end(), 0.0) / static_cast<double>(paths.size());
  out.timing.encode_wall_s = images.encode_wall_s;
  out.timing.source = images.from_cache == 0 ? "measured"
                      : images.encoded == 0  ? "measured (descriptor cache)"
                                             : "measured (partly from the descriptor cache)";
  if (images.batch_size > 1 && images.encoded > 0) {
    // The source says it in a word (the report's table shows it), the note in full.
    out.timing.source.append(", t_e from batches of " + std::to_string(images.batch_size));
    out.notes.push_back(std::string("t_e from batches: ")
                            .append(std::to_string(images.encoded))
                            .append(" images encoded in ")
                            .append(std::to_string(images.batches))
                            .append(" encode_batch calls of up to ")
                            .append(std::to_string(images.batch_size))
                            .append(" images; each image's t_e is its batch's encode time divided by the batch's "
                                    "size (decoding is timed per image, apart)"));
  }
  out.queries.assign(std::make_move_iterator(images.descriptors.begin()),
                     std::make_move_iterator(images.descriptors.begin() + static_cast<long>(num_queries)));
  out.refs.assign(std::make_move_iterator(images.descriptors.begin() + static_cast<long>(num_queries)),
                  std::make_move_iterator(images.descriptors.end()));
  return out;
}

}  // namespace vprbench
