#include "vprbench/pipeline/sweep.h"

#include <optional>
#include <set>

#include "vprbench/analysis/sweep.h"
#include "vprbench/core/error.h"
#include "vprbench/pipeline/evaluate.h"
#include "vprbench/report/html_report.h"
#include "vprbench/results/provenance.h"
#include "vprbench/results/results_json.h"
#include "vprbench/results/sweep_csv.h"
#include "vprbench/results/sweep_json.h"

namespace vprbench {

namespace {

std::string param_sweep_join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out.append(out.empty() ? "" : ", ").append(s);
  return out;
}

}  // namespace

results::SweepDocument run_sweep(const SweepOptions& options) {
  analysis::SweepPlan plan = analysis::expand_sweep(options.technique, options.parameters);
  if (options.eval.datasets.size() != 1)
    throw Error("sweep: give exactly one --dataset (got " + std::to_string(options.eval.datasets.size()) + ")");
  const auto sweep_file = options.eval.out / "sweep.json";

  // A resumed or appended sweep continues the one already in the folder (same technique, same parameters): its
  // values come first, then this command's new ones, so that evaluate() sees every run of the sweep (a resume of
  // an interrupted --append then works with the append's own command).
  std::optional<results::SweepDocument> earlier;
  if (options.eval.mode != OutputMode::kNew && std::filesystem::exists(sweep_file)) {
    earlier = results::read_sweep_json(sweep_file);
    if (earlier->technique != plan.base_spec || earlier->parameters != plan.parameters)
      throw Error(sweep_file.string() + ": a sweep of " + param_sweep_join(earlier->parameters) + " of '" +
                  earlier->technique + "', not of " + param_sweep_join(plan.parameters) + " of '" + plan.base_spec +
                  "' (use another --out)");
    std::vector<analysis::SweepParameter> merged;
    for (const auto& name : plan.parameters) merged.push_back({name, {}});
    std::set<std::string> added;  // run names: a value given again is not added twice
    const auto add = [&](const std::string& run, const std::vector<std::string>& values) {
      if (!added.insert(run).second) return;
      for (std::size_t k = 0; k < merged.size(); ++k) merged[k].values.push_back(values[k]);
    };
    for (const auto& p : earlier->points) add(p.run, p.values);
    for (const auto& step : plan.steps) add(step.name, step.values);
    plan = analysis::expand_sweep(options.technique, merged);
  }
  EvaluateOptions eval = options.eval;
  eval.techniques.clear();
  eval.technique_names.clear();
  std::vector<analysis::SweepRunRef> refs;
  for (const auto& step : plan.steps) {
    eval.techniques.push_back(step.spec);
    eval.technique_names.push_back(step.name);
    refs.push_back({step.values, step.name});
  }
  // The report is drawn once sweep.json exists, so that it has the sweep's section.
  eval.write_report = false;
  const EvaluateSummary summary = evaluate(eval);

  const results::ResultsDocument run_results = results::read_results_json(summary.results_json);
  std::string dataset = earlier ? earlier->dataset : std::string();
  if (dataset.empty())
    for (const auto& run : run_results.runs)
      if (run.technique.name == plan.steps.front().name) dataset = run.dataset.name;
  results::SweepDocument doc;
  static_cast<results::Provenance&>(doc) = results::provenance_now(options.eval.command_line, options.eval.protocol);
  doc.dataset = dataset;
  doc.technique = plan.base_spec;
  doc.parameters = plan.parameters;
  doc.points = analysis::sweep_points(run_results, dataset, refs, summary.results_json.string(), doc.metrics);
  results::write_sweep_json(doc, sweep_file);
  results::write_sweep_csv(doc, options.eval.out / "sweep.csv");
  if (options.eval.write_report) (void)write_report_files(options.eval.out);
  return doc;
}

}  // namespace vprbench
