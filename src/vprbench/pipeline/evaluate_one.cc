#include "vprbench/pipeline/evaluate_one.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/core/phase_log.h"
#include "vprbench/core/progress.h"
#include "vprbench/core/stderr_lock.h"
#include "vprbench/io/npy_block_file.h"
#include "vprbench/search/block_scorer.h"
#include "vprbench/search/dense_scorer.h"
#include "vprbench/search/faiss_search.h"
#include "vprbench/search/sgemm_reference.h"
#include "vprbench/search/stream_search.h"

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
    if (o.heading_threshold_deg && d.layout == "gps-csv")
      note += ", heading within " + number_text(*o.heading_threshold_deg) + " degrees";
    if (o.soft_radius_m) note += "; soft ground truth within " + number_text(*o.soft_radius_m) + " m";
    if (!o.database_dir.empty())
      note += "; read from the loose folders --database " + o.database_dir.string() + " --queries " +
              o.queries_dir.string();
  } else if ((d.layout == "dbstruct-mat" || d.layout == "msls") && o.soft_radius_m) {
    note = "soft ground truth (" + d.layout + "): refs beyond the positives but within " +
           number_text(*o.soft_radius_m) + " m of the query count neither way";
  } else if (d.layout == "frame-aligned" && o.frame_tolerance) {
    note = "ground truth built by the frame-aligned layout: query i matches refs i-" +
           std::to_string(*o.frame_tolerance) + "..i+" + std::to_string(*o.frame_tolerance);
    if (o.soft_tolerance_frames)
      note += "; soft ground truth within " + std::to_string(*o.soft_tolerance_frames) + " frames";
  }
  return note;
}

// The Faiss search of a dense-descriptor technique: its top K, gt_ranks within it (a rank beyond K unknown, recorded
// as K: "K or later", which RecallRate@N for N <= K reads rightly). mAP, which needs every rank, is then undefined.
std::vector<QueryRanking> faiss_rankings(TechniqueOutput& output, const Technique& technique, const Dataset& dataset,
                                         std::size_t keep, const EvaluateOneOptions& options, const RunContext& context,
                                         results::SearchRecord& record) {
  const auto* dense = dynamic_cast<const DenseScorer*>(output.scorer.get());
  if (!dense)
    throw Error("--search " + options.search.text() + ": technique '" + technique.name() +
                "' has no dense descriptor per image (only dot/cosine techniques: cnn, precomputed descriptors); use "
                "--search exact");
  if (options.keep_scores || !options.save_scores_npy.empty())
    throw Error("--search " + options.search.text() + " returns the top K only; the scores need --search exact");
  if (!dataset.ground_truth.soft_refs.empty())
    throw Error("--search " + options.search.text() + ": dataset '" + dataset.name +
                "' has soft ground truth, whose refs the exact search ranks last; a Faiss index would return them: use "
                "--search exact");
  const auto start = std::chrono::steady_clock::now();
  FaissSearchResult found = faiss_search(*dense, dataset.ground_truth, keep, options.search, context.threads);
  output.timing.match_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  record.backend = "faiss";
  record.factory = options.search.faiss_factory;
  record.parameters = options.search.parameters;
  record.metric = found.metric;
  record.train_s = found.train_s;
  record.add_s = found.add_s;
  record.search_s = found.search_s;
  record.top_k = std::min(keep, dense->num_refs());
  for (std::size_t q = 0; q < found.rankings.size(); ++q)
    found.rankings[q].gt_ranks.resize(dataset.ground_truth.refs[q].size(), record.top_k);
  if (output.match_time_from_scorer && dense->num_queries() != 0)
    output.timing.match_s_per_pair.reset();  // no Q x R pairs were scored
  return found.rankings;
}

// With VPRBENCH_PHASES: the search's kernel and ranking times, and for a dense inner-product search its GEMM rate
// against an sgemm measured in this process (bench/scale_search.py reads these lines).
void log_search_phases(const StreamSearchResult& searched, const TechniqueOutput& output) {
  if (!phase_log_enabled()) return;
  log_phase("search kernel", searched.kernel_s);
  log_phase("search ranking", searched.rank_s);
  log_phase("search (all)", searched.wall_s);
  const auto* dense = dynamic_cast<const DenseScorer*>(output.scorer.get());
  if (!dense || !is_inner_product(dense->similarity()) || searched.kernel_s <= 0) return;
  const double flops = 2.0 * static_cast<double>(dense->num_queries()) * static_cast<double>(dense->num_refs()) *
                       static_cast<double>(dense->queries().dims);
  // Measured once per process (about half a second), so every dense search of a run is set against the same one.
  static const double reference = [] {
    const auto start = std::chrono::steady_clock::now();
    const double gflops = sgemm_reference_gflops();
    log_phase("sgemm reference (measuring only, not part of a run)",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return gflops;
  }();
  const double rate = flops / searched.kernel_s / 1e9;
  const std::lock_guard lock(stderr_mutex());
  std::fprintf(stderr,
               "vprbench rate: search GEMM %.1f GFLOP/s (%.0f GFLOP, float64 copy-out included) = %.0f%% of this "
               "binary's sgemm reference, %.1f GFLOP/s (best of 3 square 2048 sgemm)\n",
               rate, flops / 1e9, 100.0 * rate / reference, reference);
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
    return technique.evaluate_streamed(dataset, context);
  }();
  // A whole matrix (precomputed scores) is streamed from memory like any scorer.
  std::optional<MatrixScorer> matrix;
  if (!output.scorer) matrix.emplace(output.scores);
  BlockScorer& scorer = output.scorer ? *output.scorer : *matrix;
  const std::size_t rows = scorer.num_queries(), cols = scorer.num_refs();
  if (dataset.num_refs == 0) {
    // Ground truth alone: the map size comes from the first technique's scores; reload so that
    // out-of-range ground-truth refs are dropped (and counted) against it.
    DatasetLoadOptions load_options = dataset.load_options;
    load_options.num_refs_hint = cols;
    dataset = load_dataset(dataset.root, load_options);
    const std::string warning = ground_truth_cleaning_warning(dataset.ground_truth_report, dataset.num_refs);
    if (!warning.empty()) std::fprintf(stderr, "vprbench: warning: %s\n", warning.c_str());
  } else if (rows != dataset.num_queries || cols != dataset.num_refs) {
    throw Error("technique '" + spec_as_given + "' produced " + std::to_string(rows) + " x " + std::to_string(cols) +
                " scores for dataset '" + dataset.name + "' of " + std::to_string(dataset.num_queries) + " queries x " +
                std::to_string(dataset.num_refs) + " refs");
  }
  EvaluatedRun run;
  const std::size_t keep = std::max(depth, ranking_depth(metrics));

  if (!options.search.exact()) {
    run.rankings = faiss_rankings(output, technique, dataset, keep, options, context, run.record.search);
  } else {
    // What the blocks also go to: the --save-scores file, the full matrix where asked for (and not already here).
    std::optional<NpyBlockFile> npy;
    if (!options.save_scores_npy.empty()) npy.emplace(options.save_scores_npy, rows, cols);
    const bool assemble = options.keep_scores && output.scorer;
    if (assemble) run.scores = ScoreMatrix(rows, cols);
    StreamSearchOptions stream;
    stream.threads = context.threads;
    // Progress and the phase times for a search that scores (a matrix read from a file has nothing to show).
    const bool show_matching = context.show_progress && output.scorer != nullptr;
    if (npy || assemble)
      stream.on_block = [&](std::size_t q0, std::size_t q1, std::size_t r0, std::size_t r1, const double* block,
                            std::size_t ld) {
        if (npy) npy->write_block(q0, q1, r0, r1, block, ld);
        if (assemble)
          for (std::size_t q = q0; q < q1; ++q)
            std::copy(block + (q - q0) * ld, block + (q - q0) * ld + (r1 - r0), run.scores.row(q) + r0);
      };
    Progress progress(technique.name() + ": matching " + std::to_string(rows) + " x " + std::to_string(cols), "queries",
                      rows, ProgressStyle::for_stderr(show_matching));
    std::size_t reported = 0;
    stream.on_queries_done = [&](std::size_t done) {
      progress.advance(done - reported);
      reported = done;
    };
    const StreamSearchResult searched = [&] {
      const PhaseTimer phase("matching and ranking " + technique.name());
      return stream_search(scorer, dataset.ground_truth, keep, stream);
    }();
    progress.finish();
    run.rankings = searched.rankings;
    if (npy) npy->commit();
    if (output.scorer) {
      output.timing.match_wall_s = searched.wall_s;
      if (output.match_time_from_scorer && rows * cols != 0)
        output.timing.match_s_per_pair = searched.kernel_s / static_cast<double>(rows * cols);
      finish_match_timing(output);
    }
    log_search_phases(searched, output);
    if (show_matching)
      std::fprintf(stderr, "%s: searched %zu x %zu in blocks of %zu x %zu: kernel %.2f s, ranking %.2f s, all %.2f s\n",
                   technique.name().c_str(), rows, cols, searched.query_block, searched.ref_block, searched.kernel_s,
                   searched.rank_s, searched.wall_s);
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
  if (!run.record.search.exact()) {
    run.record.metrics.map = MetricValue::undefined(
        "not computed: the Faiss search (--search " + options.search.text() +
        ") knows ground-truth ranks within the top " + std::to_string(run.record.search.top_k) + " only");
    run.record.notes.push_back(
        "searched by Faiss (" + options.search.text() + ", " + run.record.search.metric +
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
  if (auto note = built_ground_truth_note(dataset); !note.empty()) run.record.notes.push_back(std::move(note));
  if (!dataset.ground_truth.soft_refs.empty())
    run.record.notes.push_back("soft ground truth: " + std::to_string(soft_moved) +
                               " query-ref pairs beyond the positives but within the soft bound were ranked last "
                               "(neither correct nor wrong; docs/metrics.md)");
  if (auto note = all_queries_recall_note(run.record.metrics, dataset.ground_truth, metrics.protocol); !note.empty())
    run.record.notes.push_back(std::move(note));
  if (options.keep_scores && !output.scorer) run.scores = std::move(output.scores);
  return run;
}

}  // namespace vprbench::pipeline
