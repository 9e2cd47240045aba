#include "vprbench/pipeline/gt_sweep.h"

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/analysis/gt_sweep.h"
#include "vprbench/core/error.h"
#include "vprbench/core/protocol.h"
#include "vprbench/core/version.h"
#include "vprbench/pipeline/evaluate_one.h"
#include "vprbench/pipeline/gt_sweep_console.h"
#include "vprbench/pipeline/output_folder.h"
#include "vprbench/pipeline/prepare.h"
#include "vprbench/report/html_report.h"
#include "vprbench/results/gt_sweep_csv.h"
#include "vprbench/results/gt_sweep_json.h"
#include "vprbench/results/provenance.h"

namespace vprbench {

namespace fs = std::filesystem;

GtSweepSummary run_gt_sweep(const GtSweepCommandOptions& options) {
  options.check();
  analysis::GtSweepSettings settings;
  settings.centre = analysis::parse_gt_centre(options.centre);
  settings.tolerances = analysis::parse_tolerances(options.tolerance);
  settings.metrics.protocol = parse_protocol(options.protocol);
  settings.depth = pipeline::ranking_depth(settings.metrics);

  // The same preparation as an eval's: every technique built and the dataset loaded before anything is written.
  EvaluateOptions eval;
  eval.datasets = {options.dataset};
  eval.dataset_options = options.dataset_options;
  eval.techniques = options.techniques;
  eval.metrics = settings.metrics;
  eval.out = options.out;
  eval.threads = options.threads;
  eval.images = options.images;
  eval.command_line = options.command_line;
  pipeline::Prepared prepared = pipeline::prepare(eval);
  Dataset& dataset = prepared.datasets.front().dataset;
  // The diagonal needs Q == R: refuse it now when the map size is known (ground truth alone learns it later).
  if (settings.centre == analysis::GtCentre::kDiagonal && dataset.num_refs != 0 &&
      dataset.num_queries != dataset.num_refs)
    (void)analysis::sweep_ground_truth(dataset.ground_truth, dataset.num_refs, settings.centre, 0);

  pipeline::OutputFolder folder(options.out, OutputMode::kBeside, options.command_line);
  const fs::path json_file = options.out / "gt_sweep.json";
  const fs::path csv_file = options.out / "gt_sweep.csv";
  for (const auto& file : {json_file, csv_file}) {
    if (!fs::exists(file)) continue;
    if (!options.force)
      throw Error(file.string() +
                  ": a ground-truth sweep is already there; use --force to replace it, or choose "
                  "another --out");
    std::error_code ec;
    fs::remove(file, ec);
    if (ec) throw Error(file.string() + ": cannot remove the earlier file (" + ec.message() + ")");
  }

  RunContext context;
  context.threads = options.threads;
  context.show_progress = options.show_progress;
  context.images = options.images;
  context.protocol = settings.metrics.protocol;

  results::GtSweepDocument document;
  document.vprbench_version = kVersion;
  document.created_utc = results::utc_timestamp();
  document.command = options.command_line;
  document.machine = results::machine_to_json();
  document.protocol = protocol_name(settings.metrics.protocol);
  document.centre = analysis::gt_centre_name(settings.centre);
  document.tolerances = settings.tolerances;
  document.swap = options.swap;

  std::optional<results::GtSweepOrientation> original, swapped;
  GroundTruth inverted;
  std::vector<std::string> names;
  const std::size_t total = prepared.techniques.size();
  for (std::size_t i = 0; i < total; ++i) {
    auto& t = prepared.techniques[i];
    const auto start = std::chrono::steady_clock::now();
    // Evaluated once; every ground truth of the sweep reuses these scores.
    pipeline::EvaluateOneOptions keep;
    keep.keep_scores = true;
    pipeline::EvaluatedRun run =
        pipeline::evaluate_one(dataset, *t.technique, t.spec_as_given, context, settings.metrics, settings.depth, keep);
    if (!original) {
      // Built after the first run: a dataset of ground truth alone knows its map size only now.
      original = analysis::gt_sweep_skeleton("original", dataset.ground_truth, dataset.num_refs, settings);
      if (options.swap) {
        inverted = analysis::inverted_ground_truth(dataset.ground_truth, dataset.num_refs);
        swapped = analysis::gt_sweep_skeleton("swapped", inverted, dataset.num_queries, settings);
      }
    }
    analysis::gt_sweep_add_technique(*original, {t.name, &run.scores, run.record.timing}, dataset.ground_truth,
                                     settings);
    if (swapped) {
      const ScoreMatrix transposed = analysis::transposed_scores(run.scores);
      analysis::gt_sweep_add_technique(*swapped, {t.name, &transposed, run.record.timing}, inverted, settings);
    }
    document.techniques.push_back({t.name, t.technique->spec()});
    names.push_back(t.name);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "[%zu/%zu] %s: %zu x %zu scores, %zu ground truths%s (%.2f s)\n", i + 1, total, t.name.c_str(),
                 run.scores.rows, run.scores.cols, original->levels.size(), swapped ? " in both orientations" : "",
                 seconds);
  }
  analysis::fill_rank_stability(*original, names);
  document.orientations.push_back(std::move(*original));
  if (swapped) {
    analysis::fill_rank_stability(*swapped, names);
    document.orientations.push_back(std::move(*swapped));
  }
  document.dataset_name = dataset.name;
  document.dataset_path = dataset.root.string();
  document.ground_truth_file = dataset.ground_truth_report.file.string();
  document.num_queries = dataset.num_queries;
  document.num_refs = dataset.num_refs;

  results::write_gt_sweep_json(document, json_file);
  results::write_gt_sweep_csv(document, csv_file);

  for (const auto& o : document.orientations)
    std::printf("\n%s\n%s", pipeline::gt_sweep_auc_table(document, o).c_str(),
                pipeline::gt_sweep_stability_table(document, o).c_str());
  std::fflush(stdout);
  // Drawn from the files alone and made last, so that a failure there loses no result.
  if (options.write_report) {
    const ReportOutput report = write_report_files(options.out);
    std::fprintf(stderr, "report: %s\n", report.html.c_str());
  }
  return {json_file, csv_file, std::move(document)};
}

}  // namespace vprbench
