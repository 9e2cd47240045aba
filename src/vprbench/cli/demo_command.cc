#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <unistd.h>

#include "vprbench/cli/commands.h"
#include "vprbench/core/error.h"
#include "vprbench/dataset/synthetic_dataset.h"
#include "vprbench/pipeline/evaluate.h"

namespace vprbench::cli {

namespace fs = std::filesystem;

namespace {

// A fresh folder for the demo: --out when given (it must be new or empty, so old results are never mixed
// in), else a new folder under the system's temporary directory, kept so the user can open the report.
fs::path demo_folder(const std::string& out) {
  if (out.empty()) {
    std::string pattern = (fs::temp_directory_path() / "vprbench-demo-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw Error(pattern + ": cannot create a temporary folder for the demo");
    return pattern;
  }
  const fs::path dir(out);
  std::error_code ec;
  if (fs::exists(dir, ec) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec)))
    throw Error(out + ": already exists and is not an empty folder; give a new --out folder");
  fs::create_directories(dir, ec);
  if (ec) throw Error(out + ": cannot create folder: " + ec.message());
  return dir;
}

}  // namespace

void add_demo_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "demo", "Generate a small synthetic two-traversal dataset and evaluate hog and cohog on it (docs/demo.md)");
  struct Args {
    std::string out, protocol = "standard";
    unsigned seed = 1;
    int threads = 0;
  };
  auto args = std::make_shared<Args>();
  sub->add_option("--out", args->out, "output folder, new or empty (default: a new temporary folder)");
  sub->add_option("--protocol", args->protocol, "metric definitions: standard (corrected) or vprbench (the original's)")
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "seed of the synthetic route")->capture_default_str();
  sub->add_option("--threads", args->threads, "worker threads (0 = all cores)")->capture_default_str();
  actions.emplace_back(sub, [args] {
    const fs::path root = demo_folder(args->out);
    SyntheticDatasetOptions dataset;
    dataset.seed = args->seed;
    const fs::path dataset_dir = root / "synthetic_route";
    write_synthetic_dataset(dataset_dir, dataset);
    std::printf("dataset: %s (%d query + %d ref images, %dx%d, ground truth +-%d frame)\n", dataset_dir.c_str(),
                dataset.frames, dataset.frames, dataset.width, dataset.height, dataset.tolerance);

    EvaluateOptions options;
    options.datasets = {dataset_dir};
    options.techniques = {"hog", "cohog"};
    options.metrics.protocol = parse_protocol(args->protocol);
    options.threads = args->threads;
    options.out = root / "results";
    options.show_progress = isatty(fileno(stderr));
    const EvaluateSummary summary = evaluate(options);

    std::printf("results: %s\n", summary.results_json.c_str());
    std::printf("summary: %s\n", (options.out / "summary.csv").c_str());
    const fs::path report = options.out / "report.html";
    if (fs::exists(report)) {
      std::printf("report:  %s\n", report.c_str());
    } else {
      std::printf("report:  vprbench report %s\n", options.out.c_str());
    }
    std::printf("next: vprbench eval --dataset %s --technique hog --technique cohog:et=0.5 --out OTHER_DIR\n",
                dataset_dir.c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
