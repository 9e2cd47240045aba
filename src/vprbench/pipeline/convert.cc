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

fs::path convert_without_trailing_slash(fs::path p) {
  p = p.lexically_normal();
  if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();
  return p;
}

// Refuses an OUT that would mix or lose something: a file, or a folder with anything in it, unless --force
// and an earlier convert wrote it.
void check_convert_out(const fs::path& out, bool force) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(out, ec))) return;
  if (!fs::is_directory(out, ec)) throw Error(out.string() + ": --out exists and is not a folder");
  if (fs::is_empty(out, ec)) return;
  if (!force)
    throw Error(out.string() +
                ": --out is not empty; give a new or empty folder, or --force to replace what an "
                "earlier convert wrote there");
  if (!fs::is_regular_file(out / "convert.json", ec))
    throw Error(out.string() +
                ": --force replaces only a folder that convert wrote (it holds convert.json), and this one has none; "
                "remove it yourself or give another --out");
}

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
  const fs::path out = convert_without_trailing_slash(options.out);
  const DatasetWriter& writer = dataset_writer_named(options.to);  // an unknown --to fails before any reading
  check_convert_out(out, options.force);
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
