#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <unistd.h>

#include "vprbench/cli/commands.h"
#include "vprbench/cli/run_flags.h"
#include "vprbench/core/error.h"
#include "vprbench/dataset/synthetic_dataset.h"
#include "vprbench/dataset/variations/make_variations.h"
#include "vprbench/pipeline/evaluate.h"
#include "vprbench/pipeline/invariance.h"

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

// The demo's variation set: four of the generator's axes (two of the camera's pose, two of the light), five
// steps each, so that it renders and scores in well under a second yet shows both kinds of curve.
MakeVariationsOptions demo_variations(const fs::path& from, const fs::path& out, int threads, bool progress) {
  MakeVariationsOptions options;
  options.from = from;
  options.out = out;
  options.name = "synthetic-route-variations";
  options.plan.axes = {"yaw", "lateral", "exposure", "light"};
  options.plan.ranges = {
      {"yaw", {0, 20, 5}}, {"lateral", {0, 2, 0.5}}, {"exposure", {0, -4, -1}}, {"light", {0, 80, 20}}};
  options.threads = threads;
  options.show_progress = progress;
  return options;
}

}  // namespace

void add_demo_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* sub = app.add_subcommand(
      "demo",
      "Generate a small synthetic two-traversal dataset, evaluate hog and cohog on it and analyse their invariance "
      "(docs/demo.md)");
  struct Args {
    std::string out, protocol = "standard";
    unsigned seed = 1;
    int threads = 0;
  };
  auto args = std::make_shared<Args>();
  sub->add_option("--out", args->out, "output folder, new or empty (default: a new temporary folder)");
  add_protocol_flag(sub, args->protocol);
  sub->add_option("--seed", args->seed, "seed of the synthetic route")->capture_default_str();
  add_threads_flag(sub, args->threads);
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
    options.protocol = parse_protocol(args->protocol);
    options.threads = args->threads;
    options.out = root / "results";
    options.show_progress = isatty(fileno(stderr));
    // One report for both analyses, written once by the invariance step (it keeps the evaluation's sections).
    options.write_report = false;
    const EvaluateSummary summary = evaluate(options);

    std::printf("results: %s\n", summary.results_json.c_str());
    std::printf("summary: %s\n", (options.out / "summary.csv").c_str());

    // The invariance analysis, written beside the evaluation so that one report holds both.
    const fs::path variations_dir = root / "variations";
    const MakeVariationsSummary made =
        make_variations(demo_variations(dataset_dir, variations_dir, args->threads, options.show_progress));
    std::printf("variations: %s (%zu images: ref %zu and ref %zu under yaw, lateral, exposure and light)\n",
                variations_dir.c_str(), made.images, made.place_a, made.place_b);
    InvarianceCommandOptions invariance;
    invariance.datasets = {variations_dir};
    invariance.techniques = options.techniques;
    invariance.protocol = options.protocol;
    invariance.threads = args->threads;
    invariance.out = options.out;
    invariance.show_progress = options.show_progress;
    invariance.command_line = invoked_command_line();
    const InvarianceSummary invariance_summary = run_invariance(invariance);
    std::printf("\ninvariance: %s\n", invariance_summary.invariance_json.c_str());

    const fs::path report = options.out / "report.html";
    if (fs::exists(report)) {
      std::printf("report:  %s (evaluation and invariance)\n", report.c_str());
    } else {
      std::printf("report:  vprbench report %s\n", options.out.c_str());
    }
    std::printf("next: vprbench eval --dataset %s --technique hog --technique cohog:et=0.5 --out OTHER_DIR\n",
                dataset_dir.c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
