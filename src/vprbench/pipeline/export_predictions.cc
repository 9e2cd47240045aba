#include "vprbench/pipeline/export_predictions.h"

#include <algorithm>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "vprbench/core/error.h"
#include "vprbench/core/version.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/results/per_query_csv.h"
#include "vprbench/results/provenance.h"
#include "vprbench/results/results_json.h"

namespace vprbench::pipeline {

namespace {

namespace fs = std::filesystem;

const results::RunRecord& export_find_run(const results::ResultsDocument& doc, const ExportPredictionsOptions& o,
                                          const fs::path& results_file) {
  std::vector<std::string> datasets;
  for (const auto& d : doc.datasets())
    if (doc.find(d, o.technique)) datasets.push_back(d);
  if (datasets.empty()) {
    std::string known;
    for (const auto& t : doc.techniques()) known += (known.empty() ? "" : ", ") + t;
    throw Error(results_file.string() + ": no technique \"" + o.technique + "\" (it has: " + known + ")");
  }
  std::string list;
  for (const auto& d : datasets) list += (list.empty() ? "" : ", ") + d;
  if (o.dataset.empty()) {
    if (datasets.size() > 1)
      throw Error(results_file.string() + ": \"" + o.technique + "\" ran on several datasets (" + list +
                  "): choose one with --dataset");
    return *doc.find(datasets.front(), o.technique);
  }
  const auto* run = doc.find(o.dataset, o.technique);
  if (!run)
    throw Error(results_file.string() + ": \"" + o.technique + "\" did not run on dataset \"" + o.dataset +
                "\" (it ran on: " + list + ")");
  return *run;
}

// The image's path relative to the dataset root (hloc's names), or absolute when it lies elsewhere.
std::string export_image_name(const fs::path& image, const fs::path& root) {
  const fs::path absolute = fs::absolute(image).lexically_normal();
  const fs::path relative = absolute.lexically_relative(root);
  const std::string name = (relative.empty() || *relative.begin() == "..") ? absolute.string() : relative.string();
  if (name.find_first_of(" \t\r\n") != std::string::npos)
    throw Error(image.string() +
                ": the image's name holds white space, which a pairs file (split on white "
                "space) cannot carry");
  return name;
}

std::string export_image_path(const fs::path& image) {
  const std::string path = fs::absolute(image).lexically_normal().string();
  if (path.find_first_of("\r\n") != std::string::npos)
    throw Error(image.string() + ": the image's path holds a line break, which a predictions file cannot carry");
  return path;
}

void export_check_out(const fs::path& out, bool folder, bool force) {
  std::error_code ec;
  const auto status = fs::symlink_status(out, ec);
  if (!fs::exists(status)) return;
  if (folder) {
    if (!fs::is_directory(status)) throw Error(out.string() + ": --out exists and is not a folder");
    if (fs::is_empty(out, ec) || force) return;
    throw Error(out.string() + ": --out is not empty; give a new or empty folder, or --force to replace it");
  }
  if (fs::is_directory(status)) throw Error(out.string() + ": --out is a folder; give the pairs file's name");
  if (!force) throw Error(out.string() + ": --out exists; give another name, or --force to replace it");
}

}  // namespace

ExportPredictionsSummary export_predictions(const ExportPredictionsOptions& o) {
  const bool vpr_methods = o.to == "vpr-methods";
  if (!vpr_methods && o.to != "pairs")
    throw Error("--to: no predictions format named \"" + o.to + "\" (known: vpr-methods, pairs)");
  if (o.out.empty()) throw Error("--out: give the file (pairs) or folder (vpr-methods) to write");
  export_check_out(o.out, vpr_methods, o.force);
  const fs::path results_file = o.outdir / "results.json";
  const results::ResultsDocument doc = results::read_results_json(results_file);
  const results::RunRecord& run = export_find_run(doc, o, results_file);
  if (run.per_query_csv.empty())
    throw Error(results_file.string() + ": the run of \"" + o.technique + "\" on \"" + run.dataset.name +
                "\" has no per-query CSV");
  const fs::path csv = o.outdir / run.per_query_csv;
  const auto rows = results::read_per_query_csv(csv);
  const Dataset dataset = load_dataset(run.dataset.path, o.load);
  if (!dataset.has_images())
    throw Error(run.dataset.path + ": the dataset has no images, so its predictions have no names to export");
  if (dataset.query_images.size() != rows.size() || dataset.ref_images.size() != run.dataset.refs)
    throw Error(run.dataset.path + ": the dataset now has " + std::to_string(dataset.query_images.size()) +
                " queries and " + std::to_string(dataset.ref_images.size()) + " refs, but the run of " + csv.string() +
                " had " + std::to_string(rows.size()) + " and " + std::to_string(run.dataset.refs));

  // The CSV keeps min(eval's --top-k, R) refs per query; asking for more would export fewer without saying so.
  std::size_t kept = 0;
  for (const auto& row : rows) kept = std::max(kept, row.top_refs.size());
  const std::size_t k = o.top_k == 0 ? kept : o.top_k;
  if (k > kept && kept < dataset.ref_images.size())
    throw Error(csv.string() + ": holds the top " + std::to_string(kept) + " refs per query, fewer than --top-k " +
                std::to_string(k) + "; rerun eval with --top-k " + std::to_string(k));

  ExportPredictionsSummary summary;
  summary.dataset = run.dataset.name;
  summary.technique = o.technique;
  summary.queries = rows.size();
  summary.top_k = std::min(k, kept);
  summary.out = o.out;
  const auto ref_of = [&](int r) -> const fs::path& {
    if (r < 0 || static_cast<std::size_t>(r) >= dataset.ref_images.size())
      throw Error(csv.string() + ": ref " + std::to_string(r) + " is outside the dataset's 0.." +
                  std::to_string(dataset.ref_images.size() - 1));
    return dataset.ref_images[static_cast<std::size_t>(r)];
  };
  const auto query_of = [&](std::size_t q) -> const fs::path& {
    if (q >= dataset.query_images.size())
      throw Error(csv.string() + ": query " + std::to_string(q) + " is outside the dataset's 0.." +
                  std::to_string(dataset.query_images.size() - 1));
    return dataset.query_images[q];
  };

  nlohmann::json provenance = {{"format", "vprbench-export-predictions"},
                               {"version", 1},
                               {"vprbench_version", kVersion},
                               {"created_utc", results::utc_timestamp()},
                               {"command", o.command},
                               {"machine", results::machine_to_json()},
                               {"to", o.to},
                               {"results", fs::absolute(results_file).lexically_normal().string()},
                               {"per_query_csv", fs::absolute(csv).lexically_normal().string()},
                               {"dataset", run.dataset.name},
                               {"dataset_path", run.dataset.path},
                               {"technique", o.technique},
                               {"top_k", summary.top_k},
                               {"queries", rows.size()}};
  if (vpr_methods) {
    // VPR-methods-evaluation's visualizations.save_file_with_paths, one file per query named {q:03d}.txt.
    std::error_code ec;
    if (o.force) fs::remove_all(o.out / "preds", ec);
    for (const auto& row : rows) {
      std::string text = "Query path:\n";
      text.append(export_image_path(query_of(row.query))).append("\n\nPredictions paths:\n");
      const std::size_t n = std::min(summary.top_k, row.top_refs.size());
      for (std::size_t i = 0; i < n; ++i) {
        if (i) text.push_back('\n');
        text.append(export_image_path(ref_of(row.top_refs[i])));
      }
      text.append("\n\nPositives paths:\n");
      for (std::size_t i = 0; i < row.ground_truth.size(); ++i) {
        if (i) text.push_back('\n');
        text.append(export_image_path(ref_of(row.ground_truth[i])));
      }
      text.push_back('\n');
      char name[32];
      std::snprintf(name, sizeof name, "%03zu.txt", row.query);
      write_file_atomically(o.out / "preds" / name, text);
      summary.predictions += n;
    }
    write_file_atomically(o.out / "export_predictions.json", provenance.dump(1) + "\n");
  } else {
    std::string text;
    for (const auto& row : rows) {
      const std::string query = export_image_name(query_of(row.query), dataset.root);
      const std::size_t n = std::min(summary.top_k, row.top_refs.size());
      for (std::size_t i = 0; i < n; ++i)
        text.append(query).append(" ").append(export_image_name(ref_of(row.top_refs[i]), dataset.root)).append("\n");
      summary.predictions += n;
    }
    write_file_atomically(o.out, text);
    fs::path about = o.out;
    about += ".json";
    write_file_atomically(about, provenance.dump(1) + "\n");
  }
  return summary;
}

}  // namespace vprbench::pipeline
