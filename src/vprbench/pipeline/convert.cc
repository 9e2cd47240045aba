#include "vprbench/pipeline/convert.h"

#include <nlohmann/json.hpp>

#include "vprbench/core/error.h"
#include "vprbench/core/version.h"
#include "vprbench/dataset/writers/dataset_writers.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/partial_folder.h"
#include "vprbench/results/provenance.h"

namespace vprbench::pipeline {

namespace {

namespace fs = std::filesystem;

// True when `inner` is `outer` or lies below it (both absolute and normal).
bool convert_path_within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

nlohmann::json convert_provenance(const ConvertOptions& options, const Dataset& source, const ConvertSummary& s) {
  return {{"format", "vprbench-convert"},
          {"version", 1},
          {"vprbench_version", kVersion},
          {"created_utc", results::utc_timestamp()},
          {"command", options.command},
          {"machine", results::machine_to_json()},
          {"to", s.to},
          {"images", s.images_placed == 0  ? "none"
                     : options.copy_images ? "copies"
                                           : "symbolic links"},
          {"images_placed", s.images_placed},
          {"source",
           {{"path", source.root.string()},
            {"layout", source.layout},
            {"ground_truth_file", source.ground_truth_report.file.string()},
            {"queries", s.queries},
            {"refs", s.refs},
            {"true_negatives", s.true_negatives}}}};
}

}  // namespace

ConvertSummary convert_dataset(const ConvertOptions& options) {
  if (options.out.empty()) throw Error("--out: give the folder to write the converted dataset into");
  const fs::path out = folder_without_trailing_slash(options.out);
  const DatasetWriter& writer = dataset_writer_named(options.to);  // an unknown --to fails before any reading
  check_replaceable_out(out, options.force, "convert.json",
                        "--out is not empty; give a new or empty folder, or --force to replace what an earlier convert "
                        "wrote there",
                        "--force replaces only a folder that convert wrote (it holds convert.json), and this one has "
                        "none; remove it yourself or give another --out");
  const Dataset source = load_dataset(options.from, options.load);
  // The written layouts hold one set of positives per query: dropping the soft band would change the metrics.
  for (const auto& soft : source.ground_truth.soft_refs)
    if (!soft.empty())
      throw Error(options.from.string() +
                  ": has a soft ground truth (--soft-radius / --soft-tolerance), which the written layouts cannot "
                  "hold; convert without it");
  std::error_code ec;
  const fs::path out_absolute = fs::absolute(out, ec).lexically_normal();
  if (convert_path_within(out_absolute, source.root))
    throw Error(out.string() + ": --out lies inside the source dataset " + source.root.string() +
                "; give a folder outside it");

  ConvertSummary summary;
  summary.out = out;
  summary.source_layout = source.layout;
  summary.to = writer.name;
  summary.queries = source.ground_truth.num_queries();
  summary.refs = source.has_images() ? source.ref_images.size() : source.num_refs;
  summary.true_negatives = source.ground_truth.num_true_negatives();

  if (!out.parent_path().empty()) fs::create_directories(out.parent_path(), ec);
  PartialFolder partial(out, "conversion");
  summary.images_placed = writer.write(source, partial.path(), DatasetWriteOptions{options.copy_images});
  write_file_atomically(partial.path() / "convert.json", convert_provenance(options, source, summary).dump(1) + "\n");
  partial.move_to(out);
  return summary;
}

}  // namespace vprbench::pipeline
