#include "vprbench/pipeline/evaluate.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "vprbench/core/number_text.h"
#include "vprbench/core/version.h"
#include "vprbench/io/npy.h"
#include "vprbench/pipeline/evaluate_one.h"
#include "vprbench/pipeline/prepare.h"
#include "vprbench/report/html_report.h"
#include "vprbench/results/metric_table.h"
#include "vprbench/results/per_query_csv.h"
#include "vprbench/results/provenance.h"
#include "vprbench/results/results_json.h"
#include "vprbench/results/summary_csv.h"

namespace vprbench {

namespace {

std::string console_text(const MetricValue& value) { return value.value ? fixed_text(*value.value, 4) : "undefined"; }

// PCU compares each technique's t_e with the slowest technique on the same dataset.
void fill_pcu(std::vector<results::RunRecord>& runs) {
  std::vector<std::string> datasets;
  for (const auto& run : runs)
    if (std::find(datasets.begin(), datasets.end(), run.dataset.name) == datasets.end())
      datasets.push_back(run.dataset.name);
  for (const auto& dataset : datasets) {
    std::optional<double> max_encode;
    for (const auto& run : runs)
      if (run.dataset.name == dataset && run.timing.encode_s_per_image)
        max_encode = std::max(max_encode.value_or(0.0), *run.timing.encode_s_per_image);
    for (auto& run : runs)
      if (run.dataset.name == dataset)
        run.metrics.pcu = compute_pcu(run.metrics.accuracy, run.timing.encode_s_per_image, max_encode);
  }
}

}  // namespace

EvaluateSummary evaluate(const EvaluateOptions& options) {
  pipeline::Prepared prepared = pipeline::prepare(options);

  results::ResultsDocument document;
  document.vprbench_version = kVersion;
  document.created_utc = results::utc_timestamp();
  document.command = options.command_line;
  document.machine = results::machine_to_json();
  document.protocol = protocol_name(options.metrics.protocol);
  const auto results_file = options.out / "results.json";
  RunContext context;
  context.threads = options.threads;
  context.show_progress = options.show_progress;
  context.images = options.images;
  context.protocol = options.metrics.protocol;

  const std::size_t total = prepared.datasets.size() * prepared.techniques.size();
  for (auto& dataset : prepared.datasets) {
    for (auto& technique : prepared.techniques) {
      const auto start = std::chrono::steady_clock::now();
      pipeline::EvaluatedRun run = pipeline::evaluate_one(dataset.dataset, *technique.technique,
                                                          technique.spec_as_given, context, options.metrics);
      results::RunRecord& record = run.record;
      record.dataset.name = dataset.name;
      record.technique.name = technique.name;
      if (record.metrics.num_nan_queries)
        std::fprintf(stderr, "vprbench: warning: %s on %s: %zu queries have NaN scores (see results.json notes)\n",
                     technique.name.c_str(), dataset.name.c_str(), record.metrics.num_nan_queries);

      const std::string stem = dataset.file_stem + "/" + technique.file_stem;
      record.per_query_csv = "per_query/" + stem + ".csv";
      results::write_per_query_csv(options.out / record.per_query_csv,
                                   results::per_query_rows(run.rankings, dataset.dataset.ground_truth));
      if (options.save_scores) {
        const std::vector<float> scores(run.scores.values.begin(), run.scores.values.end());
        record.scores_npy = "scores/" + stem + ".npy";
        write_npy(options.out / record.scores_npy, scores.data(), {run.scores.rows, run.scores.cols});
      }
      document.runs.push_back(std::move(record));
      // Keep what is finished on disk at every step: a later failure loses nothing already computed.
      write_results_json(results_file, document);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const Metrics& m = document.runs.back().metrics;
      std::fprintf(stderr, "[%zu/%zu] %s x %s: %s %s, %s %s (%.2f s)\n", document.runs.size(), total,
                   dataset.name.c_str(), technique.name.c_str(),
                   results::metric_column(results::MetricId::kAucPr).label.c_str(), console_text(m.auc_pr).c_str(),
                   "RecallRate@1", console_text(m.accuracy).c_str(), seconds);
    }
  }

  fill_pcu(document.runs);
  document.complete = true;
  write_results_json(results_file, document);
  results::write_summary_csv(options.out / "summary.csv", results::summary_of(document));
  // The report is drawn from results.json alone, so it is made last and a failure there loses no result.
  if (options.write_report) (void)write_report_files(options.out);
  return {results_file, document.runs.size()};
}

}  // namespace vprbench
