#include <cstdio>
#include <memory>

#include <unistd.h>

#include "vprbench/cli/commands.h"
#include "vprbench/technique/cnn/regionvlad_vocabulary.h"

namespace vprbench::cli {

void add_train_regionvlad_vocabulary_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "train-regionvlad-vocabulary",
      "Train the regionvlad words by k-means of the regions of datasets' images (docs/techniques.md)");
  struct Args {
    std::vector<std::string> datasets;
    std::string out;
    cnn::RegionVladVocabularyOptions options;
  };
  auto args = std::make_shared<Args>();
  auto& o = args->options;
  sub->add_option("--dataset", args->datasets, "dataset folder: every image of query/ and ref/ is used (repeatable)")
      ->required();
  sub->add_option("--out", args->out, "vocabulary .npy to write (then: --technique regionvlad:vocabulary=FILE)")
      ->required();
  sub->add_option(
         "--technique", o.technique,
         "regionvlad spec giving the network, pre-processing and regions (model=, config=, mean=, layer=, regions=)")
      ->capture_default_str();
  sub->add_option("--words", o.words, "visual words (k-means centres)")->capture_default_str();
  sub->add_option("--seed", o.seed, "random seed (region sampling, k-means++)")->capture_default_str();
  sub->add_option("--max-regions", o.max_regions, "regions sampled for k-means, all images together (0 = all)")
      ->capture_default_str();
  sub->add_option("--iterations", o.max_iterations, "most k-means iterations")->capture_default_str();
  actions.emplace_back(sub, [args] {
    auto options = args->options;
    for (const auto& d : args->datasets) options.datasets.emplace_back(d);
    options.show_progress = isatty(fileno(stderr));
    const cnn::RegionVladVocabularyResult result = cnn::train_regionvlad_vocabulary(options);
    for (const auto& note : result.notes) std::fprintf(stderr, "train-regionvlad-vocabulary: note: %s\n", note.c_str());
    cnn::write_regionvlad_vocabulary(args->out, result.centers);
    std::printf("%s: %d words x %d, from %zu images (%zu regions, %zu used), %d k-means iterations%s\n",
                args->out.c_str(), result.centers.rows, result.centers.cols, result.images, result.regions_found,
                result.regions_used, result.iterations, result.converged ? "" : " (not converged)");
    std::printf("use it as: --technique %s%svocabulary=%s\n", options.technique.c_str(),
                options.technique.find(':') == std::string::npos ? ":" : ",", args->out.c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
