#include "vprbench/analysis/search_comparison.h"

#include <algorithm>

#include "vprbench/core/error.h"
#include "vprbench/search/search_backend.h"

namespace vprbench::analysis {

namespace {

// The --search text the run was made with (search/search_backend.h writes it the same way for eval).
std::string search_text_of(const results::SearchRecord& search) {
  if (search.exact()) return "exact";
  SearchBackend backend;
  backend.faiss_factory = search.factory;
  backend.parameters = search.parameters;
  return backend.text();
}

std::optional<double> recall_at_of(const results::RunRecord& run, int n) {
  const auto it = run.metrics.recall_at_n.find(n);
  return it == run.metrics.recall_at_n.end() ? std::nullopt : it->second.value;
}

// The search's own wall time: Faiss's three phases where recorded, else the whole matching (exact search).
std::optional<double> search_seconds(const results::RunRecord& run) {
  const auto& s = run.search;
  if (!s.exact() && s.train_s && s.add_s && s.search_s) return *s.train_s + *s.add_s + *s.search_s;
  return run.timing.match_wall_s;
}

void require_same(const std::string& what, const std::string& a, const std::string& b, const SearchRun& first,
                  const SearchRun& other) {
  if (a != b)
    throw Error("compare-search: " + other.folder + " has " + what + " '" + b + "' but " + first.folder + " has '" + a +
                "': only the search may differ");
}

}  // namespace

SearchComparison compare_search_runs(const std::vector<SearchRun>& runs, const std::vector<int>& recall_at) {
  if (runs.size() < 2) throw Error("compare-search: needs at least two evaluations (an exact one and another)");
  const auto exact = std::find_if(runs.begin(), runs.end(), [](const SearchRun& r) { return r.run->search.exact(); });
  if (exact == runs.end())
    throw Error("compare-search: none of the " + std::to_string(runs.size()) +
                " evaluations was searched exactly; add one made with --search exact (the default) as the baseline");
  const SearchRun& first = *exact;
  SearchComparison out;
  out.dataset = first.run->dataset.name;
  out.technique = first.run->technique.name;
  out.spec = first.run->technique.spec;
  out.queries = first.run->dataset.queries;
  out.baseline = static_cast<std::size_t>(exact - runs.begin());
  for (const auto& r : runs) {
    require_same("dataset", out.dataset, r.run->dataset.name, first, r);
    require_same("technique spec", out.spec, r.run->technique.spec, first, r);
    require_same("protocol", first.run->protocol, r.run->protocol, first, r);
    require_same("query count", std::to_string(out.queries), std::to_string(r.run->dataset.queries), first, r);
  }
  // The N every run reports (a Faiss run reports N up to its top K).
  for (const auto& [n, value] : first.run->metrics.recall_at_n) {
    const bool everywhere = std::all_of(runs.begin(), runs.end(),
                                        [&, n = n](const SearchRun& r) { return recall_at_of(*r.run, n).has_value(); });
    const bool asked = recall_at.empty() || std::find(recall_at.begin(), recall_at.end(), n) != recall_at.end();
    if (everywhere && asked) out.recall_at.push_back(n);
  }
  if (out.recall_at.empty() && !recall_at.empty()) {
    std::string asked;
    for (const int n : recall_at) asked.append(asked.empty() ? "" : ",").append(std::to_string(n));
    throw Error("compare-search: none of the asked Recall@N (" + asked + ") is reported by every evaluation");
  }
  const std::optional<double> exact_s = search_seconds(*first.run);
  for (const auto& r : runs) {
    SearchComparisonRow row;
    row.folder = r.folder;
    row.search = search_text_of(r.run->search);
    for (const int n : out.recall_at) {
      row.recall.push_back(recall_at_of(*r.run, n));
      const auto mine = row.recall.back(), theirs = recall_at_of(*first.run, n);
      row.recall_lost.push_back(mine && theirs ? std::optional<double>(*theirs - *mine) : std::nullopt);
    }
    row.search_s = search_seconds(*r.run);
    row.train_s = r.run->search.train_s;
    row.add_s = r.run->search.add_s;
    row.query_s = r.run->search.search_s;
    if (exact_s && row.search_s && *row.search_s > 0) row.speedup = *exact_s / *row.search_s;
    if (exact_s && row.query_s && *row.query_s > 0) row.speedup_queries_only = *exact_s / *row.query_s;
    out.rows.push_back(std::move(row));
  }
  return out;
}

}  // namespace vprbench::analysis
