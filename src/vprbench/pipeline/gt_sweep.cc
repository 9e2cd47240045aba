#include "vprbench/pipeline/gt_sweep.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/analysis/gt_sweep.h"
#include "vprbench/core/error.h"
#include "vprbench/core/protocol.h"
#include "vprbench/pipeline/evaluate_one.h"
#include "vprbench/pipeline/gt_sweep_console.h"
#include "vprbench/pipeline/prepare.h"
#include "vprbench/pipeline/record_folder.h"
#include "vprbench/report/html_report.h"
#include "vprbench/results/gt_sweep_csv.h"
#include "vprbench/results/gt_sweep_json.h"
#include "vprbench/results/provenance.h"

namespace vprbench {

namespace fs = std::filesystem;

namespace {

// A resumed sweep continues the one in the folder: the same dataset, settings and first techniques.
void check_resumable(const results::GtSweepDocument& earlier, const results::GtSweepDocument& wanted, Protocol protocol,
                     const pipeline::Prepared& prepared, const fs::path& file) {
  results::check_same_protocol(earlier, protocol, file);
  const auto differs = [&](const std::string& what, const std::string& had, const std::string& now) {
    throw Error(file.string() + ": the sweep there was made with " + what + " " + had + ", not " + now +
                "; resume with the command that made it: " + earlier.command);
  };
  if (earlier.dataset_name != wanted.dataset_name) differs("--dataset", earlier.dataset_name, wanted.dataset_name);
  if (earlier.centre != wanted.centre) differs("--centre", earlier.centre, wanted.centre);
  if (earlier.tolerances != wanted.tolerances) differs("another", "--tolerance", "this one");
  if (earlier.swap != wanted.swap) differs("--swap", earlier.swap ? "on" : "off", wanted.swap ? "on" : "off");
  if (!(earlier.rank_by == wanted.rank_by) || earlier.metrics != wanted.metrics)
    differs("--rank-by", results::column_of(earlier.rank_by).key, results::column_of(wanted.rank_by).key);
  for (std::size_t i = 0; i < earlier.techniques.size(); ++i)
    if (i >= prepared.techniques.size() || earlier.techniques[i].name != prepared.techniques[i].name ||
        earlier.techniques[i].spec != prepared.techniques[i].technique->spec())
      differs("technique", "'" + earlier.techniques[i].spec + "'",
              i < prepared.techniques.size() ? "'" + prepared.techniques[i].technique->spec() + "'" : "none");
}

}  // namespace

GtSweepSummary run_gt_sweep(const GtSweepCommandOptions& options) {
  options.check();
  results::GtSweepDocument document;  // before the folder, whose signal watch writes it until the folder is gone
  static_cast<results::Provenance&>(document) = results::provenance_now(options.command_line, options.protocol);
  document.centre = analysis::gt_centre_name(options.centre);
  document.tolerances = options.tolerances;
  document.swap = options.swap;
  document.rank_by = options.rank_by;
  if (document.rank_by_index() == document.metrics.size()) document.metrics.push_back(options.rank_by);

  analysis::GtSweepSettings settings;
  settings.centre = options.centre;
  settings.tolerances = options.tolerances;
  settings.metrics.protocol = options.protocol;
  settings.recorded = document.metrics;
  settings.rank_by = document.rank_by_index();
  // RecallRate@N beyond the protocol's range (1..20, or 1..19 under vprbench) is computed where it is recorded.
  const int widest_default = options.protocol == Protocol::kVprBench ? 19 : 20;
  for (const auto& metric : document.metrics)
    if (metric.recall_n > widest_default) settings.metrics.recall_at.push_back(metric.recall_n);
  if (!settings.metrics.recall_at.empty())
    for (int n = widest_default; n >= 1; --n) settings.metrics.recall_at.insert(settings.metrics.recall_at.begin(), n);
  settings.depth = pipeline::ranking_depth(settings.metrics);

  // The same preparation as an eval's: every technique built and the dataset loaded before anything is written.
  PrepareOptions what;
  what.datasets = {options.dataset};
  what.dataset_options = options.dataset_options;
  what.techniques = options.techniques;
  pipeline::Prepared prepared = pipeline::prepare(what);
  Dataset& dataset = prepared.datasets.front().dataset;
  // The diagonal needs Q == R: refuse it now when the map size is known (ground truth alone learns it later).
  if (settings.centre == analysis::GtCentre::kDiagonal && dataset.num_refs != 0 &&
      dataset.num_queries != dataset.num_refs)
    (void)analysis::sweep_ground_truth(dataset.ground_truth, dataset.num_refs, settings.centre, 0);

  document.dataset_name = dataset.name;

  pipeline::RecordFolder folder(options.out, options.command_line);
  const fs::path json_file = options.out / "gt_sweep.json";
  const fs::path csv_file = options.out / "gt_sweep.csv";
  pipeline::RecordFiles files;
  files.command = "gt-sweep";
  files.what = "a ground-truth sweep";
  files.main = "gt_sweep.json";
  files.beside = {"gt_sweep.csv"};
  if (auto earlier = folder.claim_record(files, options.mode, options.force, &results::read_gt_sweep_json)) {
    check_resumable(*earlier, document, options.protocol, prepared, json_file);
    const results::Provenance now = document;
    document = std::move(*earlier);
    static_cast<results::Provenance&>(document) = now;
  }
  const std::size_t done = document.techniques.size();
  const auto write_record = [&] {
    results::write_gt_sweep_json(document, json_file);
    results::write_gt_sweep_csv(document, csv_file);
  };
  folder.watch_record(
      files,
      [&] {
        document.complete = false;
        write_record();
        return "the sweeps of the " + std::to_string(document.techniques.size()) + " finished techniques";
      },
      options.exit_on_interrupt);

  RunContext context;
  context.threads = options.threads;
  context.show_progress = options.show_progress;
  context.images = options.images;
  context.protocol = options.protocol;
  context.cache_dir = options.cache_dir;

  const auto find_orientation = [&](const std::string& name) {
    for (auto& o : document.orientations)
      if (o.name == name) return &o;
    return static_cast<results::GtSweepOrientation*>(nullptr);
  };
  GroundTruth inverted;
  const std::size_t total = prepared.techniques.size();
  for (std::size_t i = done; i < total; ++i) {
    auto& t = prepared.techniques[i];
    const auto start = std::chrono::steady_clock::now();
    // Evaluated once; every ground truth of the sweep reuses these scores.
    pipeline::EvaluateOneOptions keep;
    keep.keep_scores = true;
    pipeline::EvaluatedRun run =
        pipeline::evaluate_one(dataset, *t.technique, t.spec_as_given, context, settings.metrics, settings.depth, keep);
    if (options.swap && inverted.refs.empty())
      inverted = analysis::inverted_ground_truth(dataset.ground_truth, dataset.num_refs);
    folder.write([&] {
      if (document.orientations.empty()) {
        // Built after the first run: a dataset of ground truth alone knows its map size only now.
        document.orientations.push_back(
            analysis::gt_sweep_skeleton("original", dataset.ground_truth, dataset.num_refs, settings));
        if (options.swap)
          document.orientations.push_back(
              analysis::gt_sweep_skeleton("swapped", inverted, dataset.num_queries, settings));
      }
      analysis::gt_sweep_add_technique(*find_orientation("original"), {t.name, &run.scores, run.record.timing},
                                       dataset.ground_truth, settings);
      if (options.swap) {
        const ScoreMatrix transposed = analysis::transposed_scores(run.scores);
        analysis::gt_sweep_add_technique(*find_orientation("swapped"), {t.name, &transposed, run.record.timing},
                                         inverted, settings);
      }
      document.techniques.push_back({t.name, t.technique->spec()});
      document.dataset_path = dataset.root.string();
      document.ground_truth_file = dataset.ground_truth_report.file.string();
      document.num_queries = dataset.num_queries;
      document.num_refs = dataset.num_refs;
      // Keep what is finished on disk at every step: a later failure loses nothing already computed.
      write_record();
    });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "[%zu/%zu] %s: %zu x %zu scores, %zu ground truths%s (%.2f s)\n", i + 1, total, t.name.c_str(),
                 run.scores.rows, run.scores.cols, document.orientations.front().levels.size(),
                 options.swap ? " in both orientations" : "", seconds);
  }
  folder.write_last([&] {
    std::vector<std::string> names;
    for (const auto& t : document.techniques) names.push_back(t.name);
    for (auto& o : document.orientations)
      analysis::fill_rank_stability(o, names, document.rank_by_index(), document.rank_by);
    document.complete = true;
    write_record();
  });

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
