#include "vprbench/cli/dataset_flags.h"

#include <cmath>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset.h"

namespace vprbench::cli {

DatasetLoadOptions DatasetFlags::options() const {
  DatasetLoadOptions out;
  out.format = format;
  out.msls_subset = msls_subset;
  const auto positive = [](double v, const char* flag) {
    if (!(v > 0) || !std::isfinite(v))
      throw Error(std::string(flag).append(": expected a positive number of metres, got ").append(std::to_string(v)));
    return v;
  };
  if (positive_radius_option && positive_radius_option->count())
    out.positive_radius_m = positive(positive_radius, "--positive-radius");
  if (soft_radius_option && soft_radius_option->count()) out.soft_radius_m = positive(soft_radius, "--soft-radius");
  if (out.soft_radius_m && out.positive_radius_m && *out.soft_radius_m < *out.positive_radius_m)
    throw Error("--soft-radius: must be at least --positive-radius (the soft band lies beyond the positives)");
  if (heading_option && heading_option->count()) {
    if (!(heading_threshold > 0 && heading_threshold <= 180))
      throw Error("--heading-threshold: expected degrees in (0, 180], got " + std::to_string(heading_threshold));
    out.heading_threshold_deg = heading_threshold;
  }
  if (frame_tolerance_option && frame_tolerance_option->count()) out.frame_tolerance = frame_tolerance;
  if (soft_tolerance_option && soft_tolerance_option->count()) out.soft_tolerance_frames = soft_tolerance;
  if (out.soft_tolerance_frames && out.frame_tolerance && *out.soft_tolerance_frames < *out.frame_tolerance)
    throw Error("--soft-tolerance: must be at least --frame-tolerance");
  if (loose()) {
    // CLI11 has checked that both are given; what they name is checked here, before any other work.
    for (const auto& [flag, dir] : {std::pair{"--database", database}, std::pair{"--queries", queries}}) {
      std::error_code ec;
      const auto status = std::filesystem::status(dir, ec);
      if (status.type() == std::filesystem::file_type::not_found)
        throw Error(std::string(flag).append(": ").append(dir).append(": folder does not exist"));
      if (!std::filesystem::is_directory(status))
        throw Error(std::string(flag).append(": ").append(dir).append(": is not a folder"));
    }
    if (!format.empty() && format != "gmberton")
      throw Error("--format: " + format + " cannot read --database/--queries, which are gmberton's loose folders");
    out.database_dir = database;
    out.queries_dir = queries;
  }
  return out;
}

std::filesystem::path DatasetFlags::loose_dataset_path() const { return loose_dataset_root(database, queries); }

void add_dataset_flags(CLI::App* sub, const std::shared_ptr<DatasetFlags>& flags, CLI::Option* dataset_option) {
  flags->database_option = sub->add_option(
      "--database", flags->database,
      "with --queries: a loose folder of database images named in gmberton's way (@utm_east@utm_north@...), read "
      "with --queries as one dataset, no dataset folder needed");
  flags->queries_option =
      sub->add_option("--queries", flags->queries, "with --database: the loose folder of query images");
  flags->database_option->needs(flags->queries_option);
  flags->queries_option->needs(flags->database_option);
  if (dataset_option) {
    flags->database_option->excludes(dataset_option);
    flags->queries_option->excludes(dataset_option);
    const std::string dataset_name = dataset_option->get_name();
    sub->parse_complete_callback([dataset_option, flags, dataset_name] {
      if (dataset_option->count() == 0 && flags->database_option->count() == 0)
        throw CLI::RequiredError(dataset_name + " is required (or --database with --queries)",
                                 CLI::ExitCodes::RequiredError);
    });
  }
  sub->add_option("--format", flags->format,
                  "read every --dataset with this layout instead of detecting it (`vprbench formats` lists them)");
  flags->positive_radius_option = sub->add_option(
      "--positive-radius", flags->positive_radius,
      "geo-tagged datasets: a reference within this many metres of a query is a positive (default 25, or the "
      "dbStruct's posDistThr)");
  flags->soft_radius_option =
      sub->add_option("--soft-radius", flags->soft_radius,
                      "soft ground truth: references within this wider radius (metres) count neither as correct "
                      "nor as wrong");
  flags->frame_tolerance_option =
      sub->add_option("--frame-tolerance", flags->frame_tolerance,
                      "frame-aligned traversals: query i's positives are references i-k..i+k");
  flags->soft_tolerance_option = sub->add_option(
      "--soft-tolerance", flags->soft_tolerance,
      "soft ground truth of a frame-indexed dataset (VPR-Bench template, frame-aligned): references r with |r - q| "
      "<= K that are not positives of query q count neither way");
  flags->heading_option =
      sub->add_option("--heading-threshold", flags->heading_threshold,
                      "GPS CSV with headings: a positive must also face within this many degrees of the query");
  sub->add_option("--msls-subset", flags->msls_subset,
                  "MSLS: keep only these queries: all (default), night, day, sideways, forward, backward");
}

}  // namespace vprbench::cli
