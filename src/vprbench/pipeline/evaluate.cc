#include "vprbench/pipeline/evaluate.h"

#include "vprbench/analysis/run_statistics.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <set>

#include "vprbench/core/error.h"
#include "vprbench/core/phase_log.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/npy.h"
#include "vprbench/pipeline/console_report.h"
#include "vprbench/pipeline/evaluate_one.h"
#include "vprbench/pipeline/prepare.h"
#include "vprbench/pipeline/record_folder.h"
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
      // An append of what the folder already holds is not run again, and says so (it is not an error: the command
      // may add other pairs besides).
      if (mode == OutputMode::kAppend)
        std::fprintf(stderr, "vprbench: note: '%s' on '%s' is already in %s (spec %s); not run again\n", t.name.c_str(),
                     d.name.c_str(), results_file.string().c_str(), done.technique.spec.c_str());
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

// What an interruption needs to write the folder as it stands; touched only under the RecordFolder's lock.
struct RunState {
  ResultsDocument document;  // header; runs are rebuilt from the slots on every write
  std::vector<Slot> slots;
  const Slot* current = nullptr;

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
  options.check();
  pipeline::Prepared prepared = pipeline::prepare(options);
  RunState state;  // before the folder, whose signal watch reads it until the folder is gone
  pipeline::RecordFolder folder(options.out, options.command_line);
  const auto results_file = options.out / "results.json";
  pipeline::RecordFiles files;
  files.command = "eval";
  files.what = "an evaluation";
  files.appendable = true;
  files.main = "results.json";
  files.whole_folder = true;
  const std::optional<ResultsDocument> earlier =
      folder.claim_record(files, options.mode, options.force, &results::read_results_json);
  if (earlier) results::check_same_protocol(*earlier, options.protocol, results_file);
  MetricsOptions metrics = options.metrics;
  metrics.protocol = options.protocol;

  static_cast<results::Provenance&>(state.document) = results::provenance_now(options.command_line, options.protocol);
  state.slots = plan(prepared, earlier, options.mode, results_file);

  folder.watch(
      [&](const char* signal) {
        ResultsDocument doc = state.snapshot();
        doc.complete = false;
        doc.interrupted = results::Interruption{
            state.current && state.current->dataset ? state.current->dataset->name : "",
            state.current && state.current->technique ? state.current->technique->name : "", signal};
        results::write_results_json(results_file, doc);
        write_summaries(options, doc);
        std::string line = std::string(signal) + ": stopped";
        if (!doc.interrupted->technique.empty())
          line.append(" during ").append(doc.interrupted->technique).append(" on ").append(doc.interrupted->dataset);
        line.append("; the ").append(std::to_string(doc.runs.size())).append(" finished runs are in ");
        line.append(results_file.string()).append(" (complete: false); ");
        return line + pipeline::resume_hint("eval", options.exit_on_interrupt);
      },
      options.exit_on_interrupt);

  RunContext context;
  context.threads = options.threads;
  context.show_progress = options.show_progress;
  context.images = options.images;
  context.protocol = options.protocol;
  context.cache_dir = options.cache_dir;
  const std::size_t top_k = options.top_k ? options.top_k : pipeline::ranking_depth(metrics);

  std::size_t index = 0;
  const std::size_t total = state.slots.size();
  for (auto& slot : state.slots) {
    ++index;
    if (slot.record) continue;
    std::string stem;
    folder.write([&] {
      state.current = &slot;
      stem = free_stem(state.slots, slot.dataset->file_stem + "/" + slot.technique->file_stem);
    });
    auto& dataset = *slot.dataset;
    auto& technique = *slot.technique;
    const auto start = std::chrono::steady_clock::now();
    pipeline::EvaluateOneOptions one;
    one.search = options.search;
    // The scores go into the .npy block by block as the search makes them (a memory-mapped file).
    if (options.save_scores) one.save_scores_npy = options.out / ("scores/" + stem + ".npy");
    pipeline::EvaluatedRun run = pipeline::evaluate_one(dataset.dataset, *technique.technique, technique.spec_as_given,
                                                        context, metrics, top_k, one);
    RunRecord& record = run.record;
    record.dataset.name = dataset.name;
    record.technique.name = technique.name;
    if (record.metrics.num_non_finite_queries)
      std::fprintf(stderr,
                   "vprbench: warning: %s on %s: %zu queries have non-finite scores (%zu NaN, %zu infinite; see "
                   "results.json notes)\n",
                   technique.name.c_str(), dataset.name.c_str(), record.metrics.num_non_finite_queries,
                   record.metrics.num_nan_scores, record.metrics.num_infinite_scores);

    folder.write([&] {
      record.per_query_csv = "per_query/" + stem + ".csv";
      results::write_per_query_csv(options.out / record.per_query_csv,
                                   results::per_query_rows(run.rankings, dataset.dataset.ground_truth, top_k));
      if (options.save_scores) record.scores_npy = "scores/" + stem + ".npy";
      slot.record = std::move(record);
      state.current = nullptr;
      // Keep what is finished on disk at every step: a later failure loses nothing already computed.
      results::write_results_json(results_file, state.snapshot());
    });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "%s\n", pipeline::run_line(*slot.record, index, total, seconds).c_str());
  }

  ResultsDocument doc;
  folder.write_last([&] {
    doc = state.snapshot();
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
  });
  std::fprintf(stderr, "\n%s", pipeline::final_table(doc).c_str());
  return {results_file, doc.runs.size()};
}

}  // namespace vprbench
