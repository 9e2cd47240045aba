#include <cstdio>

#include "vprbench/cli/commands.h"
#include "vprbench/cli/dataset_flags.h"
#include "vprbench/cli/image_flags.h"
#include "vprbench/cli/run_flags.h"
#include "vprbench/core/error.h"
#include "vprbench/pipeline/encode.h"

namespace vprbench::cli {

void add_encode_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "encode", "Encode descriptors: one shard of a dataset into a --cache folder, or a list of images into OUT.npy");
  struct Args {
    std::string dataset, technique, cache, shard = "0/1", image_list, out;
    std::vector<std::string> images;
    int threads = 0;
    ImageReadOptions image_options;
  };
  auto args = std::make_shared<Args>();
  sub->add_option("--technique", args->technique, "technique spec, e.g. hog, netvlad:..., cnn:model=...")->required();
  auto* dataset = sub->add_option("--dataset", args->dataset, "dataset folder whose queries and refs are encoded");
  sub->add_option("--cache", args->cache, "descriptor cache folder (docs/cache.md), with --dataset");
  sub->add_option("--shard", args->shard, "encode shard i of N (0 <= i < N) of the dataset's images, e.g. 2/8")
      ->capture_default_str();
  auto* images = sub->add_option("--images", args->images, "image files, written as rows of --out in this order");
  auto* list =
      sub->add_option("--image-list", args->image_list, "a text file naming one image a line (instead of --images)");
  sub->add_option("--out", args->out, "OUT.npy: an (N, D) float32 array of the descriptors of --images");
  add_threads_flag(sub, args->threads);
  images->excludes(dataset);
  list->excludes(dataset);
  images->excludes(list);
  add_image_read_flags(sub, args->image_options);
  auto dataset_flags = std::make_shared<DatasetFlags>();
  add_dataset_flags(sub, dataset_flags);
  actions.emplace_back(sub, [args, dataset_flags] {
    if (!args->dataset.empty()) {
      if (!args->out.empty()) throw Error("--out: goes with --images / --image-list; --dataset writes into --cache");
      EncodeShardOptions options;
      options.dataset = args->dataset;
      options.dataset_options = dataset_flags->options();
      options.technique = args->technique;
      options.cache_dir = args->cache;
      std::tie(options.shard, options.shards) = parse_shard(args->shard);
      options.threads = args->threads;
      options.show_progress = true;
      options.images = args->image_options;
      const EncodeShardSummary summary = encode_shard(options);
      std::printf("shard %zu/%zu: %zu images, %zu encoded, %zu already in the cache; marker in %s\n", options.shard,
                  options.shards, summary.images, summary.encoded, summary.from_cache, summary.marker.c_str());
      return 0;
    }
    if (args->images.empty() && args->image_list.empty())
      throw Error("encode: give --dataset D --cache DIR, or --images FILE... / --image-list LIST with --out OUT.npy");
    if (!args->cache.empty()) throw Error("--cache: goes with --dataset; --images writes --out");
    EncodeListOptions options;
    options.technique = args->technique;
    if (!args->image_list.empty()) {
      options.images = read_image_list(args->image_list);
    } else {
      for (const auto& image : args->images) options.images.emplace_back(image);
    }
    options.out = args->out;
    options.threads = args->threads;
    options.show_progress = true;
    options.image_options = args->image_options;
    encode_image_list(options);
    std::printf("%zu descriptors in %s\n", options.images.size(), options.out.c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
