#include "vprbench/pipeline/evaluate.h"

#include "vprbench/analysis/run_statistics.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <optional>
#include <set>

#include <unistd.h>

#include "vprbench/core/error.h"
#include "vprbench/core/phase_log.h"
#include "vprbench/core/version.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/npy.h"
#include "vprbench/pipeline/console_report.h"
#include "vprbench/pipeline/evaluate_one.h"
#include "vprbench/pipeline/interrupt_watch.h"
#include "vprbench/pipeline/output_folder.h"
#include "vprbench/pipeline/prepare.h"
#include "vprbench/report/html_report.h"
#include "vprbench/results/auc_pr_pivot_csv.h"
#include "vprbench/results/per_query_csv.h"
#include "vprbench/results/provenance.h"
#include "vprbench/results/results_json.h"
#include "vprbench/results/summary_csv.h"

namespace vprbench {

namespace {

using results::ResultsDocument;
using results::RunRecord;

// PCU compares each technique's t_e with the slowest technique on the same dataset.
void fill_pcu(ResultsDocument& document) {
  for (const auto& dataset : document.datasets()) {
    std::optional<double> max_encode;
    for (const auto& run : document.runs)
      if (run.dataset.name == dataset && run.timing.encode_s_per_image)
        max_encode = std::max(max_encode.value_or(0.0), *run.timing.encode_s_per_image);
    for (auto& run : document.runs)
      if (run.dataset.name == dataset)
        run.metrics.pcu = compute_pcu(run.metrics.accuracy, run.timing.encode_s_per_image, max_encode);
  }
}

// One dataset x technique pair of the plan: done already (resume, append) or to be run.
struct Slot {
  pipeline::PreparedDataset* dataset = nullptr;  // null for an earlier run outside this command (append)
  pipeline::PreparedTechnique* technique = nullptr;
  std::optional<RunRecord> record;  // set once done
};

// The pairs to fill, in the order results.json lists them: with --resume, the command's datasets x techniques
// (earlier runs in their places); with --append, the earlier runs first, then the command's new pairs.
std::vector<Slot> plan(pipeline::Prepared& prepared, const std::optional<ResultsDocument>& earlier, OutputMode mode,
                       const std::filesystem::path& results_file) {
  std::vector<Slot> slots;
  std::vector<bool> used(earlier ? earlier->runs.size() : 0, false);
  const auto find_earlier = [&](const std::string& dataset, const std::string& technique) -> int {
    if (!earlier) return -1;
    for (std::size_t i = 0; i < earlier->runs.size(); ++i)
      if (earlier->runs[i].dataset.name == dataset && earlier->runs[i].technique.name == technique)
        return static_cast<int>(i);
    return -1;
  };
  if (mode == OutputMode::kAppend)
    for (std::size_t i = 0; i < earlier->runs.size(); ++i) slots.push_back({nullptr, nullptr, earlier->runs[i]});
  for (auto& d : prepared.datasets) {
    for (auto& t : prepared.techniques) {
      const int i = find_earlier(d.name, t.name);
      if (i < 0) {
        slots.push_back({&d, &t, std::nullopt});
        continue;
      }
      const RunRecord& done = earlier->runs[static_cast<std::size_t>(i)];
      if (done.technique.spec != t.technique->spec())
        throw Error(results_file.string() + ": '" + t.name + "' on '" + d.name + "' was made with spec '" +
                    done.technique.spec + "', not '" + t.technique->spec() + "' (give the new one another name=)");
      used[static_cast<std::size_t>(i)] = true;
      if (mode == OutputMode::kResume) slots.push_back({&d, &t, done});
    }
  }
  if (mode == OutputMode::kResume)
    for (std::size_t i = 0; i < used.size(); ++i)
      if (!used[i])
        throw Error(results_file.string() + ": holds '" + earlier->runs[i].technique.name + "' on '" +
                    earlier->runs[i].dataset.name +
                    "', which this command does not ask for; resume with the command "
                    "that made it: " +
                    earlier->command);
  return slots;
}

// Everything an interruption needs to write the folder as it stands: guarded by `mutex`, which is also held
// for every write of the output folder, so a signal never lands in the middle of one.
struct RunState {
  std::mutex mutex;
  ResultsDocument document;  // header; runs are rebuilt from the slots on every write
  std::vector<Slot> slots;
  const Slot* current = nullptr;
  bool finished = false;
  std::string interrupted;  // the line said when an interruption was recorded (exit_on_interrupt false)

  ResultsDocument snapshot() const {
    ResultsDocument doc = document;
    doc.runs.clear();
    for (const auto& slot : slots)
      if (slot.record) doc.runs.push_back(*slot.record);
    return doc;
  }
};

void write_summaries(const EvaluateOptions& options, const ResultsDocument& doc) {
  std::optional<PhaseTimer> phase(std::in_place, "summaries");
  results::write_summary_csv(options.out / "summary.csv", results::summary_of(doc));
  results::write_auc_pr_pivot_csv(options.out / "summary_auc_pr.csv", results::auc_pr_pivot_of(doc));
  // The report is drawn from results.json alone, so it is made last and a failure there loses no result.
  phase.emplace("report (figures and HTML)");
  if (options.write_report) (void)write_report_files(options.out);
}

// A per-query CSV path no other run of the document uses (an --append may bring a name that sanitises to an
// earlier run's).
std::string free_stem(const std::vector<Slot>& slots, const std::string& stem) {
  const auto taken = [&](const std::string& candidate) {
    return std::any_of(slots.begin(), slots.end(), [&](const Slot& s) {
      return s.record && s.record->per_query_csv == "per_query/" + candidate + ".csv";
    });
  };
  std::string unique = stem;
  for (int i = 2; taken(unique); ++i) unique = stem + "_" + std::to_string(i);
  return unique;
}

}  // namespace

EvaluateSummary evaluate(const EvaluateOptions& options) {
  pipeline::Prepared prepared = pipeline::prepare(options);
  pipeline::OutputFolder folder(options.out, options.mode, options.command_line);
  const auto results_file = options.out / "results.json";
  const std::string protocol = protocol_name(options.metrics.protocol);
  if (folder.earlier() && folder.earlier()->protocol != protocol)
    throw Error(results_file.string() + ": made with --protocol " + folder.earlier()->protocol + ", not " + protocol);

  RunState state;
  state.document.vprbench_version = kVersion;
  state.document.created_utc = results::utc_timestamp();
  state.document.command = options.command_line;
  state.document.machine = results::machine_to_json();
  state.document.protocol = protocol;
  state.slots = plan(prepared, folder.earlier(), options.mode, results_file);

  pipeline::InterruptWatch watch([&](int signal) {
    std::lock_guard lock(state.mutex);
    if (!state.finished) {
      ResultsDocument doc = state.snapshot();
      doc.complete = false;
      doc.interrupted =
          results::Interruption{state.current && state.current->dataset ? state.current->dataset->name : "",
                                state.current && state.current->technique ? state.current->technique->name : "",
                                pipeline::signal_name(signal)};
      try {
        results::write_results_json(results_file, doc);
        write_summaries(options, doc);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "vprbench: error while recording the interruption: %s\n", e.what());
      }
      remove_temporary_files(options.out);
      std::string line = std::string(pipeline::signal_name(signal)) + ": stopped";
      if (!doc.interrupted->technique.empty())
        line.append(" during ").append(doc.interrupted->technique).append(" on ").append(doc.interrupted->dataset);
      line.append("; the ").append(std::to_string(doc.runs.size())).append(" finished runs are in ");
      line.append(results_file.string()).append(" (complete: false); ");
      line.append(options.exit_on_interrupt ? "`vprbench eval --resume` with the same options finishes it"
                                            : "the same call with resume=True finishes it");
      if (options.exit_on_interrupt) std::fprintf(stderr, "vprbench: %s\n", line.c_str());
      state.interrupted = line;
      state.finished = true;  // nothing more is written
    }
    std::fflush(stderr);
    if (options.exit_on_interrupt) _exit(128 + signal);
  });
  // Without exit_on_interrupt the loop stops at the first check after the watcher has recorded the folder.
  const auto stop_if_interrupted = [&state] {
    if (!state.interrupted.empty()) throw pipeline::RunInterrupted(state.interrupted);
  };

  RunContext context;
  context.threads = options.threads;
  context.show_progress = options.show_progress;
  context.images = options.images;
  context.protocol = options.metrics.protocol;
  context.cache_dir = options.cache_dir;
  const std::size_t top_k = options.top_k ? options.top_k : pipeline::ranking_depth(options.metrics);

  std::size_t index = 0;
  const std::size_t total = state.slots.size();
  for (auto& slot : state.slots) {
    ++index;
    if (slot.record) continue;
    {
      std::lock_guard lock(state.mutex);
      stop_if_interrupted();
      state.current = &slot;
    }
    auto& dataset = *slot.dataset;
    auto& technique = *slot.technique;
    const auto start = std::chrono::steady_clock::now();
    std::string stem;
    {
      std::lock_guard lock(state.mutex);
      stem = free_stem(state.slots, dataset.file_stem + "/" + technique.file_stem);
    }
    pipeline::EvaluateOneOptions one;
    one.search = options.search;
    // The scores go into the .npy block by block as the search makes them (a memory-mapped file).
    if (options.save_scores) one.save_scores_npy = options.out / ("scores/" + stem + ".npy");
    pipeline::EvaluatedRun run = pipeline::evaluate_one(dataset.dataset, *technique.technique, technique.spec_as_given,
                                                        context, options.metrics, top_k, one);
    RunRecord& record = run.record;
    record.dataset.name = dataset.name;
    record.technique.name = technique.name;
    if (record.metrics.num_non_finite_queries)
      std::fprintf(stderr,
                   "vprbench: warning: %s on %s: %zu queries have non-finite scores (%zu NaN, %zu infinite; see "
                   "results.json notes)\n",
                   technique.name.c_str(), dataset.name.c_str(), record.metrics.num_non_finite_queries,
                   record.metrics.num_nan_scores, record.metrics.num_infinite_scores);

    std::lock_guard lock(state.mutex);
    stop_if_interrupted();
    record.per_query_csv = "per_query/" + stem + ".csv";
    results::write_per_query_csv(options.out / record.per_query_csv,
                                 results::per_query_rows(run.rankings, dataset.dataset.ground_truth, top_k));
    if (options.save_scores) record.scores_npy = "scores/" + stem + ".npy";
    slot.record = std::move(record);
    state.current = nullptr;
    // Keep what is finished on disk at every step: a later failure loses nothing already computed.
    results::write_results_json(results_file, state.snapshot());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "%s\n", pipeline::run_line(*slot.record, index, total, seconds).c_str());
  }

  std::lock_guard lock(state.mutex);
  stop_if_interrupted();
  ResultsDocument doc = state.snapshot();
  fill_pcu(doc);
  if (options.statistics.enabled()) {
    const PhaseTimer phase("statistics");
    analysis::StatisticsOptions statistics = options.statistics;
    statistics.threads = options.threads;
    if (options.show_progress)
      std::fprintf(stderr, "statistics: bootstrapping %zu runs (%zu replicates each) and comparing them in pairs\n",
                   doc.runs.size(), statistics.replicates);
    for (const auto& note : analysis::compute_statistics(doc, options.out, statistics))
      std::fprintf(stderr, "vprbench: warning: %s\n", note.c_str());
  }
  doc.complete = true;
  {
    const PhaseTimer phase("results.json");
    results::write_results_json(results_file, doc);
  }
  write_summaries(options, doc);
  state.finished = true;
  std::fprintf(stderr, "\n%s", pipeline::final_table(doc).c_str());
  return {results_file, doc.runs.size()};
}

}  // namespace vprbench
