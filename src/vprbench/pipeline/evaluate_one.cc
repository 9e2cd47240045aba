#include "vprbench/pipeline/evaluate_one.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/core/phase_log.h"
#include "vprbench/core/progress.h"
#include "vprbench/io/npy_block_file.h"
#include "vprbench/search/block_scorer.h"
#include "vprbench/search/searcher.h"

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
                          const RunContext& context, const MetricsOptions& metrics, std::size_t depth,
                          const EvaluateOneOptions& options) {
  TechniqueOutput output = [&] {
    const PhaseTimer phase("technique " + technique.name() + " (decode, encode, t_m sampling)");
    return technique.evaluate(dataset, context);
  }();
  BlockScorer& scorer = *output.scorer;
  const std::size_t rows = scorer.num_queries(), cols = scorer.num_refs();
  if (dataset.num_refs == 0) {
    const std::string warning = settle_map_size(dataset, cols);
    if (!warning.empty()) std::fprintf(stderr, "vprbench: warning: %s\n", warning.c_str());
  } else if (rows != dataset.num_queries || cols != dataset.num_refs) {
    throw Error("technique '" + spec_as_given + "' produced " + std::to_string(rows) + " x " + std::to_string(cols) +
                " scores for dataset '" + dataset.name + "' of " + std::to_string(dataset.num_queries) + " queries x " +
                std::to_string(dataset.num_refs) + " refs");
  }
  EvaluatedRun run;
  const std::unique_ptr<Searcher> searcher = make_searcher(options.search);
  SearchRequest request;
  request.keep = std::max(depth, ranking_depth(metrics));
  request.threads = context.threads;
  request.technique = technique.name();
  request.dataset = dataset.name;
  // Progress and the search's times for a search that scores (a matrix read from a file has nothing to show).
  request.show_progress = context.show_progress && !output.scores_precomputed;
  // What the blocks also go to: the --save-scores file, the full matrix where asked for (and not already here).
  std::optional<NpyBlockFile> npy;
  if (!options.save_scores_npy.empty()) npy.emplace(options.save_scores_npy, rows, cols);
  const bool assemble = options.keep_scores;
  if (assemble) run.scores = ScoreMatrix(rows, cols);
  if (npy || options.keep_scores)  // an index has no blocks to give, and says so
    request.on_block = [&](std::size_t q0, std::size_t q1, std::size_t r0, std::size_t r1, const double* block,
                           std::size_t ld) {
      if (npy) npy->write_block(q0, q1, r0, r1, block, ld);
      if (assemble)
        for (std::size_t q = q0; q < q1; ++q)
          std::copy(block + (q - q0) * ld, block + (q - q0) * ld + (r1 - r0), run.scores.row(q) + r0);
    };
  Progress progress(technique.name() + ": matching " + std::to_string(rows) + " x " + std::to_string(cols), "queries",
                    rows, ProgressStyle::for_stderr(request.show_progress && searcher->every_rank_known()));
  std::size_t reported = 0;
  request.on_queries_done = [&](std::size_t done) {
    progress.advance(done - reported);
    reported = done;
  };
  SearchOutcome searched = searcher->search(scorer, dataset.ground_truth, request);
  progress.finish();
  run.rankings = std::move(searched.rankings);
  run.record.search = searched.facts;
  if (npy) npy->commit();
  if (!output.scores_precomputed) {
    output.timing.match_wall_s = searched.wall_s;
    if (!searcher->every_rank_known()) {
      if (output.match_time_from_scorer && rows != 0) output.timing.match_s_per_pair.reset();  // no Q x R pairs
    } else {
      if (output.match_time_from_scorer && rows * cols != 0)
        output.timing.match_s_per_pair = searched.kernel_s / static_cast<double>(rows * cols);
      finish_match_timing(output);
    }
  }
  // move_soft_refs_to_bottom's count: every in-range soft entry of a row that has a finite score.
  std::size_t soft_moved = 0;
  for (std::size_t q = 0; q < dataset.ground_truth.soft_refs.size() && q < run.rankings.size(); ++q)
    if (run.rankings[q].top1_ref >= 0)
      for (const int r : dataset.ground_truth.soft_refs[q]) soft_moved += r >= 0 && static_cast<std::size_t>(r) < cols;
  {
    const PhaseTimer phase("metrics");
    run.record.metrics = compute_metrics(run.rankings, dataset.ground_truth, dataset.num_refs, output.timing, metrics);
  }
  if (!searcher->every_rank_known()) {
    run.record.metrics.map = MetricValue::undefined("not computed: the Faiss search (--search " + searcher->text() +
                                                    ") knows ground-truth ranks within the top " +
                                                    std::to_string(run.record.search.top_k) + " only");
    run.record.notes.push_back(
        "searched by Faiss (" + searcher->text() + ", " + run.record.search.metric +
        ", trained on the map): RecallRate@N for N <= " + std::to_string(run.record.search.top_k) +
        " is the index's; a ground-truth ref outside its top K has rank 'K or later' in the "
        "per-query CSV; mAP is not computed (docs/search.md)");
  }
  run.record.dataset = facts_of(dataset);
  run.record.technique.spec = technique.spec();
  run.record.protocol = protocol_name(metrics.protocol);
  run.record.timing = output.timing;
  run.record.descriptor = output.descriptor;
  run.record.notes.insert(run.record.notes.begin(), run.record.metrics.notes.begin(), run.record.metrics.notes.end());
  run.record.notes.insert(run.record.notes.end(), output.notes.begin(), output.notes.end());
  run.record.notes.insert(run.record.notes.end(), dataset.ground_truth_notes.begin(), dataset.ground_truth_notes.end());
  if (!dataset.ground_truth.soft_refs.empty())
    run.record.notes.push_back("soft ground truth: " + std::to_string(soft_moved) +
                               " query-ref pairs beyond the positives but within the soft bound were ranked last "
                               "(neither correct nor wrong; docs/metrics.md)");
  if (auto note = all_queries_recall_note(run.record.metrics, dataset.ground_truth, metrics.protocol); !note.empty())
    run.record.notes.push_back(std::move(note));
  return run;
}

}  // namespace vprbench::pipeline
