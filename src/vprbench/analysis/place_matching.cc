#include "vprbench/analysis/place_matching.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "vprbench/core/error.h"
#include "vprbench/core/version.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/npy.h"
#include "vprbench/metrics/metrics_json.h"
#include "vprbench/report/html_report.h"
#include "vprbench/report/per_query_csv.h"
#include "vprbench/report/results_json.h"
#include "vprbench/search/query_ranking.h"
#include "vprbench/technique/registry.h"

namespace vprbench {

namespace fs = std::filesystem;

namespace {

// Technique and dataset names become file names: keep them to a safe alphabet.
std::string file_safe(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return out.empty() ? "unnamed" : out;
}

// Gives each entry a name unique within the run ("HOG", "HOG-2", ...), so output files never collide.
std::vector<std::string> unique_names(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  std::map<std::string, int> seen;
  for (const auto& name : names) {
    const int n = ++seen[name];
    out.push_back(n == 1 ? name : name + "-" + std::to_string(n));
  }
  return out;
}

std::size_t ranking_depth(const MetricsOptions& options) {
  if (options.recall_at.empty()) return options.protocol == Protocol::kVprBench ? 19 : 20;
  return static_cast<std::size_t>(*std::max_element(options.recall_at.begin(), options.recall_at.end()));
}

struct Run {
  std::size_t dataset_index;
  nlohmann::json json;
  Metrics metrics;
  std::optional<double> encode_s;
};

std::string format_metric(const MetricValue& value) {
  if (!value.value) return "undefined";
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", *value.value);
  return text;
}

void write_summary_csv(const fs::path& file, const std::vector<std::string>& dataset_names,
                       const std::vector<std::string>& technique_names, const std::vector<Run>& runs) {
  std::ostringstream out;
  out.precision(10);
  out << "dataset";
  for (const auto& t : technique_names) out << ',' << t;
  out << '\n';
  for (std::size_t d = 0; d < dataset_names.size(); ++d) {
    out << dataset_names[d];
    std::size_t column = 0;
    for (const auto& run : runs) {
      if (run.dataset_index != d) continue;
      out << ',';
      if (run.metrics.auc_pr.value) out << *run.metrics.auc_pr.value;
      ++column;
    }
    for (; column < technique_names.size(); ++column) out << ',';
    out << '\n';
  }
  write_file_atomically(file, out.str());
}

}  // namespace

EvalSummary run_place_matching(const EvalOptions& options) {
  if (options.datasets.empty()) throw Error("eval: give at least one --dataset");
  if (options.techniques.empty()) throw Error("eval: give at least one --technique");
  if (options.out.empty()) throw Error("eval: give an output folder with --out");
  for (int n : options.metrics.recall_at)
    if (n < 1) throw Error("eval: --recall-at values must be positive integers, got " + std::to_string(n));

  // Build every technique and load every dataset first, so bad input fails before any work is done.
  std::vector<std::unique_ptr<Technique>> techniques;
  for (const auto& spec : options.techniques) techniques.push_back(create_technique(spec));
  std::vector<std::string> raw_names;
  for (const auto& t : techniques) raw_names.push_back(t->name());
  const auto technique_names = unique_names(raw_names);

  std::vector<Dataset> datasets;
  for (const auto& dir : options.datasets) {
    datasets.push_back(load_dataset(dir));
    const Dataset& d = datasets.back();
    if (d.ground_truth_report.dropped_out_of_range)
      std::fprintf(stderr, "vprbench: warning: %s: dropped %zu ground-truth ref indices outside 0..%zu\n",
                   d.ground_truth_report.file.c_str(), d.ground_truth_report.dropped_out_of_range, d.num_refs - 1);
    if (!d.has_images())
      for (std::size_t t = 0; t < techniques.size(); ++t)
        if (techniques[t]->needs_images())
          throw Error(d.root.string() + ": dataset has no query/ and ref/ images, which technique '" +
                      options.techniques[t] + "' needs (only precomputed techniques run on ground truth alone)");
  }
  std::vector<std::string> raw_dataset_names;
  for (const auto& d : datasets) raw_dataset_names.push_back(d.name);
  const auto dataset_names = unique_names(raw_dataset_names);

  nlohmann::json results = {{"vprbench_version", kVersion},
                            {"created_utc", utc_timestamp()},
                            {"command", options.command_line},
                            {"machine", machine_to_json()},
                            {"protocol", protocol_name(options.metrics.protocol)},
                            {"complete", false},
                            {"runs", nlohmann::json::array()}};
  const fs::path results_file = options.out / "results.json";
  RunContext context;
  context.threads = options.threads;
  context.show_progress = options.show_progress;
  context.protocol = options.metrics.protocol;

  std::vector<Run> runs;
  const std::size_t total = datasets.size() * techniques.size();
  for (std::size_t d = 0; d < datasets.size(); ++d) {
    Dataset& dataset = datasets[d];
    for (std::size_t t = 0; t < techniques.size(); ++t) {
      const auto start = std::chrono::steady_clock::now();
      TechniqueOutput output = techniques[t]->evaluate(dataset, context);
      if (dataset.num_refs == 0) {
        // Ground truth alone: the map size comes from the first technique's scores; reload so that
        // out-of-range ground-truth refs are dropped (and counted) against it.
        DatasetLoadOptions load_options;
        load_options.num_refs_hint = output.scores.cols;
        dataset = load_dataset(dataset.root, load_options);
      } else if (output.scores.rows != dataset.num_queries || output.scores.cols != dataset.num_refs) {
        throw Error("technique '" + options.techniques[t] + "' produced " + std::to_string(output.scores.rows) + " x " +
                    std::to_string(output.scores.cols) + " scores for dataset '" + dataset.name + "' of " +
                    std::to_string(dataset.num_queries) + " queries x " + std::to_string(dataset.num_refs) + " refs");
      }
      const auto rankings = rank_queries(output.scores, dataset.ground_truth, ranking_depth(options.metrics));
      Metrics metrics = compute_metrics(rankings, dataset.ground_truth, dataset.num_refs, output.timing, options.metrics);
      if (metrics.num_nan_queries)
        std::fprintf(stderr, "vprbench: warning: %s on %s: %zu queries have NaN scores (see results.json notes)\n",
                     technique_names[t].c_str(), dataset.name.c_str(), metrics.num_nan_queries);

      const std::string stem = file_safe(dataset_names[d]) + "/" + file_safe(technique_names[t]);
      nlohmann::json run = {{"dataset", dataset_to_json(dataset)},
                            {"technique", {{"name", technique_names[t]}, {"spec", techniques[t]->spec()}}},
                            {"protocol", protocol_name(options.metrics.protocol)},
                            {"timing", timing_to_json(output.timing)},
                            {"per_query_csv", "per_query/" + stem + ".csv"},
                            {"notes", metrics.notes}};
      run["dataset"]["name"] = dataset_names[d];
      if (output.descriptor) run["descriptor"] = descriptor_to_json(*output.descriptor);
      write_per_query_csv(options.out / "per_query" / (stem + ".csv"), rankings, dataset.ground_truth);
      if (options.save_scores) {
        std::vector<float> scores(output.scores.values.begin(), output.scores.values.end());
        write_npy(options.out / "scores" / (stem + ".npy"), scores.data(), {output.scores.rows, output.scores.cols});
        run["scores_npy"] = "scores/" + stem + ".npy";
      }
      runs.push_back({d, std::move(run), std::move(metrics), output.timing.encode_s_per_image});

      // Keep what is finished on disk at every step: a later failure loses nothing already computed.
      nlohmann::json partial = results;
      for (const auto& r : runs) {
        nlohmann::json j = r.json;
        j["metrics"] = metrics_to_json(r.metrics);
        partial["runs"].push_back(std::move(j));
      }
      write_file_atomically(results_file, partial.dump(1));
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "[%zu/%zu] %s x %s: AUC-PR %s, RecallRate@1 %s (%.2f s)\n", runs.size(), total,
                   dataset_names[d].c_str(), technique_names[t].c_str(), format_metric(runs.back().metrics.auc_pr).c_str(),
                   format_metric(runs.back().metrics.accuracy).c_str(), seconds);
    }
  }

  // PCU compares each technique's t_e with the slowest technique on the same dataset.
  for (std::size_t d = 0; d < datasets.size(); ++d) {
    std::optional<double> max_encode;
    for (const auto& run : runs)
      if (run.dataset_index == d && run.encode_s) max_encode = std::max(max_encode.value_or(0.0), *run.encode_s);
    for (auto& run : runs)
      if (run.dataset_index == d) run.metrics.pcu = compute_pcu(run.metrics.accuracy, run.encode_s, max_encode);
  }
  results["runs"] = nlohmann::json::array();
  for (auto& run : runs) {
    run.json["metrics"] = metrics_to_json(run.metrics);
    run.json["curves"] = curves_to_json(run.metrics);
    results["runs"].push_back(run.json);
  }
  results["complete"] = true;
  write_file_atomically(results_file, results.dump(1));
  write_summary_csv(options.out / "summary.csv", dataset_names, technique_names, runs);
  // The report is drawn from results.json alone, so it is made last and a failure there loses no result.
  if (options.write_report) write_report(options.out);
  return {results_file, runs.size()};
}

}  // namespace vprbench
