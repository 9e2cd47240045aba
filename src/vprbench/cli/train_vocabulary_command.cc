#include <cstdio>
#include <memory>

#include "vprbench/cli/commands.h"
#include "vprbench/cli/run_flags.h"
#include "vprbench/core/error.h"
#include "vprbench/technique/densevlad/train_vocabulary.h"

namespace vprbench::cli {

void add_train_vocabulary_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "train-vocabulary", "Train the DenseVLAD visual words and PCA-whitening on datasets' images (docs/densevlad.md)");
  struct Args {
    std::vector<std::string> datasets;
    std::string out, sizes = "4/6/8/10";
    bool no_progress = false;
    densevlad::TrainVocabularyOptions options;
  };
  auto args = std::make_shared<Args>();
  auto& o = args->options;
  sub->add_option("--dataset", args->datasets, "dataset folder: every image of query/ and ref/ is used (repeatable)")
      ->required();
  sub->add_option("--out", args->out, "vocabulary file to write (then: --technique densevlad:vocabulary=FILE)")
      ->required();
  sub->add_option("--words", o.words, "visual words (k-means centres)")->capture_default_str();
  sub->add_option("--dims", o.dims, "PCA-whitening output dims (0 = no whitening; at most images - 1 are kept)")
      ->capture_default_str();
  sub->add_option("--max-descriptors", o.max_descriptors,
                  "dense SIFT descriptors sampled for k-means, all images together")
      ->capture_default_str();
  sub->add_option("--max-images", o.max_images,
                  "images used at most (0 = all): above it a seeded random subset, for k-means and the whitening")
      ->capture_default_str();
  sub->add_option("--seed", o.seed, "random seed (descriptor sampling, k-means++)")->capture_default_str();
  sub->add_option("--sizes", args->sizes, "SIFT bin sizes in px, '/'-separated")->capture_default_str();
  sub->add_option("--step", o.sift.step, "dense grid step in px")->capture_default_str();
  add_threads_flag(sub, o.threads);
  sub->add_flag("--no-progress", args->no_progress, "no progress lines on stderr");
  actions.emplace_back(sub, [args] {
    auto options = args->options;
    for (const auto& d : args->datasets) options.datasets.emplace_back(d);
    options.sift.bin_sizes = densevlad::parse_bin_sizes(args->sizes, "--sizes");
    // As eval: a terminal gets one line updated in place, a log a plain line every few seconds.
    options.show_progress = !args->no_progress;
    const densevlad::TrainVocabularyResult result = densevlad::train_vocabulary(options);
    for (const auto& note : result.notes) std::fprintf(stderr, "train-vocabulary: note: %s\n", note.c_str());
    densevlad::write_vocabulary(args->out, result.model);
    std::printf("%s: %d words x 128, VLAD %d -> %d dims, from %zu images (%zu descriptors sampled)\n",
                args->out.c_str(), result.model.words(), result.model.vlad_dims(), result.model.output_dims(),
                result.images, result.descriptors_sampled);
    std::printf("wall time: %.1f s (dense SIFT sample %.1f s, k-means %.1f s, whitening %.1f s)\n",
                result.sample_wall_s + result.kmeans_wall_s + result.whitening_wall_s, result.sample_wall_s,
                result.kmeans_wall_s, result.whitening_wall_s);
    std::printf("use it as: --technique densevlad:vocabulary=%s\n", args->out.c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
