#include "vprbench/pipeline/evaluate_one.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/core/phase_log.h"
#include "vprbench/search/soft_exclusion.h"

namespace vprbench::pipeline {

std::size_t ranking_depth(const MetricsOptions& options) {
  if (options.recall_at.empty()) return options.protocol == Protocol::kVprBench ? 19 : 20;
  return static_cast<std::size_t>(*std::max_element(options.recall_at.begin(), options.recall_at.end()));
}

namespace {

// VPR-methods-evaluation divides R@N by every query; the standard protocol by those with a positive. Where
// some have none, the note gives the other denominator's figures too, named (docs/metrics.md).
std::string all_queries_recall_note(const Metrics& m, const GroundTruth& gt, Protocol protocol) {
  const std::size_t total = gt.num_queries(), without = gt.num_true_negatives();
  if (protocol != Protocol::kStandard || without == 0 || total == 0 || without == total) return {};
  std::string note = std::to_string(without) + " of " + std::to_string(total) +
                     " queries have no positive; the standard protocol's R@N divides by the " +
                     std::to_string(total - without) +
                     " that have one. Over all queries (VPR-methods-evaluation's denominator):";
  const double scale = static_cast<double>(total - without) / static_cast<double>(total);
  // The field's usual R@1/5/10/20 where asked for, else every N.
  const auto usual = [](int n) { return n == 1 || n == 5 || n == 10 || n == 20; };
  bool any_usual = false;
  for (const auto& [n, value] : m.recall_at_n) any_usual = any_usual || (usual(n) && value.value);
  bool first = true;
  for (const auto& [n, value] : m.recall_at_n) {
    if (!value.value || (any_usual && !usual(n))) continue;
    note.append(first ? " R@" : ", R@").append(std::to_string(n)).append(" ");
    note.append(exact_number_text(*value.value * scale));
    first = false;
  }
  return note;
}

// Layouts that build their ground truth rather than read a file say how, so that results.json does.
std::string built_ground_truth_note(const Dataset& d) {
  const DatasetLoadOptions& o = d.load_options;
  std::string note;
  if (d.layout == "gmberton" || d.layout == "gps-csv") {
    note = "ground truth built by the " + d.layout + " layout: refs within " +
           number_text(o.positive_radius_m.value_or(25.0)) + " m of the query in UTM" +
           (d.layout == "gmberton" ? " (from the image names)" : " (GPS projected with GeographicLib)");
    if (o.heading_threshold_deg) note += ", heading within " + number_text(*o.heading_threshold_deg) + " degrees";
    if (o.soft_radius_m) note += "; soft ground truth within " + number_text(*o.soft_radius_m) + " m";
  } else if (d.layout == "frame-aligned" && o.frame_tolerance) {
    note = "ground truth built by the frame-aligned layout: query i matches refs i-" +
           std::to_string(*o.frame_tolerance) + "..i+" + std::to_string(*o.frame_tolerance);
    if (o.soft_tolerance_frames)
      note += "; soft ground truth within " + std::to_string(*o.soft_tolerance_frames) + " frames";
  }
  return note;
}

}  // namespace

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
  TechniqueOutput output = [&] {
    const PhaseTimer phase("technique " + technique.name() + " (decode, encode, match, t_m sampling)");
    return technique.evaluate(dataset, context);
  }();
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
  const std::size_t keep = std::max(depth, ranking_depth(metrics));
  std::size_t soft_moved = 0;
  std::optional<PhaseTimer> phase(std::in_place, "ranking");
  if (dataset.ground_truth.soft_refs.empty()) {
    run.rankings = rank_queries(output.scores, dataset.ground_truth, keep);
  } else {
    // Soft ground truth: ranked from a copy, so that --save-scores keeps the technique's own scores.
    ScoreMatrix ranked = output.scores;
    soft_moved = move_soft_refs_to_bottom(ranked, dataset.ground_truth.soft_refs);
    run.rankings = rank_queries(ranked, dataset.ground_truth, keep);
  }
  phase.emplace("metrics");
  run.record.metrics = compute_metrics(run.rankings, dataset.ground_truth, dataset.num_refs, output.timing, metrics);
  phase.reset();
  run.record.dataset = facts_of(dataset);
  run.record.technique.spec = technique.spec();
  run.record.protocol = protocol_name(metrics.protocol);
  run.record.timing = output.timing;
  run.record.descriptor = output.descriptor;
  run.record.notes = run.record.metrics.notes;
  run.record.notes.insert(run.record.notes.end(), output.notes.begin(), output.notes.end());
  if (auto note = built_ground_truth_note(dataset); !note.empty()) run.record.notes.push_back(std::move(note));
  if (!dataset.ground_truth.soft_refs.empty())
    run.record.notes.push_back("soft ground truth: " + std::to_string(soft_moved) +
                               " query-ref pairs beyond the positives but within the soft bound were ranked last "
                               "(neither correct nor wrong; docs/metrics.md)");
  if (auto note = all_queries_recall_note(run.record.metrics, dataset.ground_truth, metrics.protocol); !note.empty())
    run.record.notes.push_back(std::move(note));
  run.scores = std::move(output.scores);
  return run;
}

}  // namespace vprbench::pipeline
