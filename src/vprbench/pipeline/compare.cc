#include "vprbench/pipeline/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vprbench/core/error.h"
#include "vprbench/core/text_table.h"
#include "vprbench/results/results_json.h"

namespace vprbench::pipeline {

namespace {

// The datasets both techniques ran on, in run order.
std::vector<std::string> compare_common_datasets(const results::ResultsDocument& doc, const std::string& a,
                                                 const std::string& b) {
  std::vector<std::string> common;
  for (const auto& d : doc.datasets())
    if (doc.find(d, a) && doc.find(d, b)) common.push_back(d);
  return common;
}

std::string compare_number(double v, const char* format = "%.3f") {
  if (!std::isfinite(v)) return "—";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string compare_interval(double lower, double upper) {
  return "[" + compare_number(lower) + ", " + compare_number(upper) + "]";
}

std::string compare_p(double p) {
  if (!std::isfinite(p)) return "—";
  return p < 0.001 ? std::string("< 0.001") : compare_number(p);
}

// A bootstrap p of 0 means no resample crossed zero: all it says is p < 2 / R.
std::string compare_bootstrap_p(double p, std::size_t replicates) {
  if (p == 0.0 && replicates > 0) return "< " + compare_number(2.0 / static_cast<double>(replicates), "%.3g");
  return compare_p(p);
}

}  // namespace

CompareResult compare_techniques(const CompareRequest& request) {
  request.statistics.check();
  if (request.a == request.b) throw Error("compare: --a and --b name the same technique \"" + request.a + "\"");
  const results::ResultsDocument doc = results::read_results_json(request.outdir / "results.json");
  const auto techniques = doc.techniques();
  for (const std::string* name : {&request.a, &request.b})
    if (std::find(techniques.begin(), techniques.end(), *name) == techniques.end()) {
      std::string known;
      for (const auto& t : techniques) known += (known.empty() ? "" : ", ") + t;
      throw Error((request.outdir / "results.json").string() + ": no technique \"" + *name + "\" (it has: " + known +
                  ")");
    }
  const auto common = compare_common_datasets(doc, request.a, request.b);
  CompareResult out;
  if (!request.dataset.empty()) {
    if (std::find(common.begin(), common.end(), request.dataset) == common.end())
      throw Error((request.outdir / "results.json").string() + ": \"" + request.a + "\" and \"" + request.b +
                  "\" did not both run on dataset \"" + request.dataset + "\"");
    out.dataset = request.dataset;
  } else if (common.size() == 1) {
    out.dataset = common.front();
  } else {
    std::string list;
    for (const auto& d : common) list += (list.empty() ? "" : ", ") + d;
    throw Error(common.empty() ? "compare: \"" + request.a + "\" and \"" + request.b + "\" share no dataset"
                               : "compare: they ran on several datasets (" + list + "): choose one with --dataset");
  }
  const analysis::BootstrappedRun a = analysis::bootstrap_run(
      analysis::sample_from_run(*doc.find(out.dataset, request.a), request.outdir), request.statistics);
  const analysis::BootstrappedRun b = analysis::bootstrap_run(
      analysis::sample_from_run(*doc.find(out.dataset, request.b), request.outdir), request.statistics);
  out.queries = a.sample.rankings.size();
  out.block_length = a.replicates.options.block_length;
  out.replicates = a.replicates.options.replicates;
  out.seed = a.replicates.options.seed;
  out.confidence = a.replicates.options.confidence;
  out.a_intervals = analysis::intervals_of(a);
  out.b_intervals = analysis::intervals_of(b);
  out.comparison = analysis::compare_runs(a, b);
  for (const auto& test : out.comparison.paired) {
    for (std::size_t i = 0; i < a.columns.size(); ++i)
      if (a.columns[i].key == test.metric) {
        out.columns.push_back(a.columns[i]);
        out.a_values.push_back(a.replicates.estimates[i]);
      }
    for (std::size_t i = 0; i < b.columns.size(); ++i)
      if (b.columns[i].key == test.metric) out.b_values.push_back(b.replicates.estimates[i]);
  }
  return out;
}

std::string compare_text(const CompareResult& r, const std::string& a, const std::string& b) {
  const int percent = static_cast<int>(std::lround(r.confidence * 100));
  std::string text = r.dataset + ": " + a + " against " + b + " on the same " + std::to_string(r.queries) +
                     " queries; " +
                     (r.block_length > 1 ? "moving-block bootstrap, L = " + std::to_string(r.block_length)
                                         : std::string("iid bootstrap")) +
                     ", " + std::to_string(r.replicates) + " replicates, seed " + std::to_string(r.seed) + ", " +
                     std::to_string(percent) + "% intervals\n\n";
  std::vector<std::vector<std::string>> rows = {{"metric", a, std::to_string(percent) + "% interval", b,
                                                 std::to_string(percent) + "% interval", a + " − " + b,
                                                 std::to_string(percent) + "% interval", "p (paired bootstrap)"}};
  for (std::size_t i = 0; i < r.columns.size(); ++i) {
    const auto& key = r.columns[i].key;
    const auto& test = r.comparison.paired[i];
    const auto ia = r.a_intervals.find(key), ib = r.b_intervals.find(key);
    rows.push_back({r.columns[i].label, compare_number(r.a_values[i]),
                    ia == r.a_intervals.end() ? "—" : compare_interval(ia->second.lower, ia->second.upper),
                    compare_number(r.b_values[i]),
                    ib == r.b_intervals.end() ? "—" : compare_interval(ib->second.lower, ib->second.upper),
                    compare_number(test.difference, "%+.3f"), compare_interval(test.lower, test.upper),
                    compare_bootstrap_p(test.p_value, test.replicates)});
  }
  text += text_table(rows, "  ");
  const auto& m = r.comparison.mcnemar;
  text += "\nMcNemar's exact test on top-1 correctness: " + std::to_string(m.a_only) + " queries right only for " + a +
          ", " + std::to_string(m.b_only) + " only for " + b + ": p = " + compare_p(m.p_value) + "\n";
  text +=
      "(p: two-sided, for this one pair; over many pairs, use the Holm-adjusted p of the report's matrix, "
      "docs/metrics.md)\n";
  return text;
}

}  // namespace vprbench::pipeline
