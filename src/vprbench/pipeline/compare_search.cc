#include "vprbench/pipeline/compare_search.h"

#include <memory>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/core/text_table.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/csv_cells.h"
#include "vprbench/results/results_json.h"

namespace vprbench::pipeline {

namespace {

// The one name among `names` that `wanted` picks: itself when given and present, the only one when not given.
std::string pick_search_name(const std::vector<std::string>& names, const std::string& wanted, const std::string& what,
                             const std::string& folder) {
  std::string listed;
  for (const auto& n : names) listed.append(listed.empty() ? "" : ", ").append(n);
  if (!wanted.empty()) {
    for (const auto& n : names)
      if (n == wanted) return n;
    throw Error(folder + ": no " + what + " '" + wanted + "' in results.json (it has " + listed + ")");
  }
  if (names.size() != 1)
    throw Error(folder + ": results.json has " + std::to_string(names.size()) + " " + what + "s (" + listed +
                "); name one with --" + what);
  return names.front();
}

std::string seconds_cell(const std::optional<double>& s) { return s ? fixed_text(*s, 3) : "—"; }
std::string ratio_cell(const std::optional<double>& r) { return r ? fixed_text(*r, 2) + "x" : "—"; }

}  // namespace

analysis::SearchComparison compare_search(const CompareSearchRequest& request) {
  // The documents must outlive the runs that point into them.
  std::vector<std::unique_ptr<results::ResultsDocument>> documents;
  std::vector<analysis::SearchRun> runs;
  for (const auto& dir : request.outdirs) {
    const std::string folder = dir.string();
    documents.push_back(std::make_unique<results::ResultsDocument>(results::read_results_json(dir / "results.json")));
    const results::ResultsDocument& doc = *documents.back();
    const std::string dataset = pick_search_name(doc.datasets(), request.dataset, "dataset", folder);
    std::vector<std::string> techniques;
    for (const auto* run : doc.runs_of(dataset)) techniques.push_back(run->technique.name);
    const std::string technique = pick_search_name(techniques, request.technique, "technique", folder);
    runs.push_back({folder, doc.find(dataset, technique)});
  }
  return analysis::compare_search_runs(runs, request.recall_at);
}

std::string compare_search_text(const analysis::SearchComparison& c) {
  std::string text = "compare-search: " + c.technique + " on " + c.dataset + " (" + std::to_string(c.queries) +
                     " queries); R@N lost = exact's R@N minus the backend's; search = the whole search (Faiss: "
                     "train + add + search), speed-up = exact's search time / the backend's\n";
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header{"search"};
  for (const int n : c.recall_at) header.push_back("R@" + std::to_string(n));
  for (const int n : c.recall_at) header.push_back("lost@" + std::to_string(n));
  for (const char* h : {"search s", "train s", "add s", "query s", "speed-up", "queries only"}) header.push_back(h);
  header.push_back("folder");
  rows.push_back(std::move(header));
  for (const auto& row : c.rows) {
    std::vector<std::string> cells{row.search};
    for (const auto& r : row.recall) cells.push_back(r ? fixed_text(*r, 4) : "—");
    for (const auto& l : row.recall_lost) cells.push_back(l ? fixed_text(*l, 4) : "—");
    for (const auto& s : {row.search_s, row.train_s, row.add_s, row.query_s}) cells.push_back(seconds_cell(s));
    cells.push_back(ratio_cell(row.speedup));
    cells.push_back(ratio_cell(row.speedup_queries_only));
    cells.push_back(row.folder);
    rows.push_back(std::move(cells));
  }
  return text + text_table(rows, "  ");
}

void write_compare_search_csv(const std::filesystem::path& file, const analysis::SearchComparison& c) {
  std::string csv = "dataset,technique,spec,folder,search";
  for (const int n : c.recall_at) csv.append(",recall_at_").append(std::to_string(n));
  for (const int n : c.recall_at) csv.append(",recall_lost_at_").append(std::to_string(n));
  csv.append(",search_s,train_s,add_s,query_s,speedup,speedup_queries_only\n");
  const auto number = [](const std::optional<double>& v) { return v ? exact_number_text(*v) : std::string(); };
  for (const auto& row : c.rows) {
    csv.append(csv_cell(c.dataset)).append(",").append(csv_cell(c.technique)).append(",").append(csv_cell(c.spec));
    csv.append(",").append(csv_cell(row.folder)).append(",").append(csv_cell(row.search));
    for (const auto& r : row.recall) csv.append(",").append(number(r));
    for (const auto& l : row.recall_lost) csv.append(",").append(number(l));
    for (const auto& v : {row.search_s, row.train_s, row.add_s, row.query_s, row.speedup, row.speedup_queries_only})
      csv.append(",").append(number(v));
    csv.append("\n");
  }
  write_file_atomically(file, csv);
}

}  // namespace vprbench::pipeline
