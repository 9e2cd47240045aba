#include "vprbench/pipeline/evaluate_one.h"

#include <algorithm>
#include <cstdio>

#include "vprbench/core/error.h"

namespace vprbench::pipeline {

std::size_t ranking_depth(const MetricsOptions& options) {
  if (options.recall_at.empty()) return options.protocol == Protocol::kVprBench ? 19 : 20;
  return static_cast<std::size_t>(*std::max_element(options.recall_at.begin(), options.recall_at.end()));
}

results::DatasetFacts facts_of(const Dataset& d) {
  return {d.name,
          d.root.string(),
          d.num_queries,
          d.num_refs,
          d.ground_truth.num_true_negatives(),
          d.has_images(),
          d.ground_truth_report.file.string(),
          d.ground_truth_report.dropped_out_of_range,
          d.ground_truth_report.emptied_queries};
}

EvaluatedRun evaluate_one(Dataset& dataset, Technique& technique, const std::string& spec_as_given,
                          const RunContext& context, const MetricsOptions& metrics, std::size_t depth) {
  TechniqueOutput output = technique.evaluate(dataset, context);
  if (dataset.num_refs == 0) {
    // Ground truth alone: the map size comes from the first technique's scores; reload so that
    // out-of-range ground-truth refs are dropped (and counted) against it.
    DatasetLoadOptions load_options = dataset.load_options;
    load_options.num_refs_hint = output.scores.cols;
    dataset = load_dataset(dataset.root, load_options);
    const std::string warning = ground_truth_cleaning_warning(dataset.ground_truth_report, dataset.num_refs);
    if (!warning.empty()) std::fprintf(stderr, "vprbench: warning: %s\n", warning.c_str());
  } else if (output.scores.rows != dataset.num_queries || output.scores.cols != dataset.num_refs) {
    throw Error("technique '" + spec_as_given + "' produced " + std::to_string(output.scores.rows) + " x " +
                std::to_string(output.scores.cols) + " scores for dataset '" + dataset.name + "' of " +
                std::to_string(dataset.num_queries) + " queries x " + std::to_string(dataset.num_refs) + " refs");
  }
  EvaluatedRun run;
  run.rankings = rank_queries(output.scores, dataset.ground_truth, std::max(depth, ranking_depth(metrics)));
  run.record.metrics = compute_metrics(run.rankings, dataset.ground_truth, dataset.num_refs, output.timing, metrics);
  run.record.dataset = facts_of(dataset);
  run.record.technique.spec = technique.spec();
  run.record.protocol = protocol_name(metrics.protocol);
  run.record.timing = output.timing;
  run.record.descriptor = output.descriptor;
  run.record.notes = run.record.metrics.notes;
  run.record.notes.insert(run.record.notes.end(), output.notes.begin(), output.notes.end());
  run.scores = std::move(output.scores);
  return run;
}

}  // namespace vprbench::pipeline
