#include "vprbench/pipeline/encode.h"

#include <fstream>

#include "vprbench/core/error.h"
#include "vprbench/core/version.h"
#include "vprbench/io/npy.h"
#include "vprbench/technique/descriptor_cache.h"
#include "vprbench/technique/encode_stage.h"
#include "vprbench/technique/registry.h"

namespace vprbench {
namespace {

const ImageTechnique& encode_image_technique(const Technique& technique, const std::string& spec) {
  const ImageTechnique* image = technique.image_technique();
  if (!image) throw Error("--technique " + spec + ": not an image technique; only those have descriptors to encode");
  return *image;
}

}  // namespace

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    std::size_t used_i = 0, used_n = 0;
    const std::string i_text = text.substr(0, slash), n_text = text.substr(slash + 1);
    const long long i = std::stoll(i_text, &used_i), n = std::stoll(n_text, &used_n);
    if (used_i != i_text.size() || used_n != n_text.size() || i < 0 || n < 1 || i >= n)
      throw std::invalid_argument(text);
    return {static_cast<std::size_t>(i), static_cast<std::size_t>(n)};
  } catch (const std::exception&) {
    throw Error("--shard: expected i/N with 0 <= i < N (e.g. 0/4), got '" + text + "'");
  }
}

EncodeShardSummary encode_shard(const EncodeShardOptions& options) {
  if (options.cache_dir.empty()) throw Error("--cache: a folder is needed for --dataset");
  if (options.shards == 0 || options.shard >= options.shards)
    throw Error("--shard: expected i/N with 0 <= i < N, got " + std::to_string(options.shard) + "/" +
                std::to_string(options.shards));
  const auto built = create_technique(options.technique);
  const ImageTechnique& technique = encode_image_technique(*built, options.technique);
  const Dataset dataset = load_dataset(options.dataset, options.dataset_options);
  if (!dataset.has_images()) throw Error(options.dataset.string() + ": no query/ and ref/ images to encode");
  std::vector<std::filesystem::path> paths = dataset.query_images;
  paths.insert(paths.end(), dataset.ref_images.begin(), dataset.ref_images.end());
  const auto [begin, end] = shard_range(options.shard, options.shards, paths.size());
  const std::vector<std::filesystem::path> mine(paths.begin() + static_cast<long>(begin),
                                                paths.begin() + static_cast<long>(end));

  EncodeStageOptions stage;
  stage.threads = options.threads;
  stage.show_progress = options.show_progress;
  stage.images = options.images;
  stage.cache_dir = options.cache_dir;
  stage.keep_descriptors = false;
  stage.producer = "shard-" + std::to_string(options.shard) + "-of-" + std::to_string(options.shards);
  stage.label =
      technique.name() + ": encoding shard " + std::to_string(options.shard) + "/" + std::to_string(options.shards);
  const EncodedImages encoded = encode_images(technique, mine, stage);

  ShardMarker marker;
  marker.spec = technique.spec();
  marker.version = kVersion;
  marker.dataset = dataset.name;
  marker.index = options.shard;
  marker.count = options.shards;
  marker.total = paths.size();
  marker.begin = begin;
  marker.end = end;
  marker.fingerprints = encoded.fingerprints;
  write_shard_marker(encoded.cache_folder, marker);

  EncodeShardSummary summary;
  summary.images = mine.size();
  summary.encoded = encoded.encoded;
  summary.from_cache = encoded.from_cache;
  summary.marker = encoded.cache_folder / "shards";
  return summary;
}

std::vector<std::filesystem::path> read_image_list(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot read the image list");
  std::vector<std::filesystem::path> out;
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    std::filesystem::path path(line);
    out.push_back(path.is_absolute() ? path : file.parent_path() / path);
  }
  if (out.empty()) throw Error(file.string() + ": the image list names no image");
  return out;
}

void encode_image_list(const EncodeListOptions& options) {
  if (options.images.empty()) throw Error("--images: no image given");
  if (options.out.empty()) throw Error("--out: an OUT.npy file is needed with --images / --image-list");
  const auto built = create_technique(options.technique);
  const ImageTechnique& technique = encode_image_technique(*built, options.technique);
  EncodeStageOptions stage;
  stage.threads = options.threads;
  stage.show_progress = options.show_progress;
  stage.images = options.image_options;
  const EncodedImages encoded = encode_images(technique, options.images, stage);
  const std::size_t n = encoded.descriptors.size();
  std::size_t dims = 0;
  std::vector<float> matrix;
  for (std::size_t i = 0; i < n; ++i) {
    const Descriptor& d = encoded.descriptors[i];
    if (d.values.rows != 1 || !d.weights.empty() || d.values.channels() != 1)
      throw Error("--technique " + technique.spec() + ": its descriptor of " + options.images[i].string() + " is " +
                  std::to_string(d.values.rows) + " x " + std::to_string(d.values.cols) +
                  (d.weights.empty() ? "" : " with weights") +
                  ", not one vector; only dense-vector techniques write an (N, D) .npy");
    if (i == 0) {
      dims = static_cast<std::size_t>(d.values.cols);
      matrix.reserve(n * dims);
    } else if (static_cast<std::size_t>(d.values.cols) != dims) {
      throw Error(options.images[i].string() + ": a descriptor of " + std::to_string(d.values.cols) +
                  " values, the first had " + std::to_string(dims));
    }
    cv::Mat row;
    d.values.convertTo(row, CV_32F);
    matrix.insert(matrix.end(), row.ptr<float>(0), row.ptr<float>(0) + dims);
  }
  write_npy(options.out, matrix.data(), {n, dims});
}

}  // namespace vprbench
