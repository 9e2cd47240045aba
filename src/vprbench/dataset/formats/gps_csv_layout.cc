// GPS CSV: DIR/database.csv and DIR/queries.csv, one image a line (name,lat,lon[,heading]; a header line
// starting with "name" is allowed), the images beside them in DIR/database/ and DIR/queries/. GeographicLib
// projects the WGS84 positions to UTM, in the zone of the data (every point must share it); positives are
// the refs within --positive-radius metres (25), and within --heading-threshold degrees when given.
#include <cmath>
#include <fstream>
#include <string>

#include "vprbench/core/error.h"
#include "vprbench/dataset/formats/entries.h"
#include "vprbench/dataset/image_position.h"
#include "vprbench/dataset/radius_positives.h"
#include "vprbench/io/text_fields.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

struct GpsSide {
  std::vector<fs::path> images;
  std::vector<ImagePosition> points;
};

std::string gps_zone_text(int zone, bool northp) {
  return zone == 0 ? std::string(northp ? "UPS north" : "UPS south") : std::to_string(zone) + (northp ? "N" : "S");
}

// Reads one side's CSV, projecting each point into `zone`/`northp` (set by the first point of the first side).
void read_gps_csv(const fs::path& csv, const fs::path& image_folder, GpsSide& side, int& zone, bool& northp,
                  std::string& zone_where) {
  std::ifstream in(csv);
  if (!in) throw Error(csv.string() + ": cannot open");
  std::string line;
  for (std::size_t line_no = 1; std::getline(in, line); ++line_no) {
    if (trim_field(line).empty()) continue;
    const auto fields = split_fields(line);
    const std::string where = csv.string() + ":" + std::to_string(line_no);
    if (line_no == 1 && !fields.empty() && trim_field(fields[0]) == "name") continue;  // header
    if (fields.size() != 3 && fields.size() != 4)
      throw Error(where + ": expected name,lat,lon[,heading], got " + std::to_string(fields.size()) + " fields");
    const std::string name(trim_field(fields[0]));
    const auto lat = parse_number(trim_field(fields[1]));
    const auto lon = parse_number(trim_field(fields[2]));
    if (name.empty()) throw Error(where + ": empty image name");
    if (!lat || !(std::fabs(*lat) <= 90.0)) throw Error(where + ": lat is not a latitude in -90..90 degrees");
    if (!lon || !(std::fabs(*lon) <= 180.0)) throw Error(where + ": lon is not a longitude in -180..180 degrees");
    ImagePosition p = position_of_wgs84(*lat, *lon);
    if (fields.size() == 4) {
      const auto heading = parse_number(trim_field(fields[3]));
      if (!heading || !std::isfinite(*heading)) throw Error(where + ": heading is not a number of degrees");
      p.heading_deg = *heading;
    }
    const int point_zone = *p.utm_zone;
    const bool point_northp = *lat >= 0;
    if (zone < 0) {
      zone = point_zone, northp = point_northp, zone_where = where;
    } else if (point_zone != zone || point_northp != northp) {
      throw Error(where + ": in UTM zone " + gps_zone_text(point_zone, point_northp) + " but " + zone_where +
                  " is in " + gps_zone_text(zone, northp) +
                  "; every point of a GPS CSV set must share one zone (split the set)");
    }
    const fs::path image = image_folder / name;
    std::error_code ec;
    if (!fs::is_regular_file(image, ec)) throw Error(where + ": image " + image.string() + " is not a file");
    side.images.push_back(image);
    side.points.push_back(p);
  }
  if (side.images.empty()) throw Error(csv.string() + ": no images listed");
}

void load_gps_csv(const fs::path& dir, const DatasetLoadOptions& options, Dataset& dataset) {
  GpsSide refs, queries;
  int zone = -1;
  bool northp = true;
  std::string zone_where;
  read_gps_csv(dir / "database.csv", dir / "database", refs, zone, northp, zone_where);
  read_gps_csv(dir / "queries.csv", dir / "queries", queries, zone, northp, zone_where);
  if (options.heading_threshold_deg) {
    if (!(*options.heading_threshold_deg >= 0.0 && *options.heading_threshold_deg <= 180.0))
      throw Error("--heading-threshold: must be 0..180 degrees");
    for (const auto* side : {&refs, &queries})
      for (std::size_t i = 0; i < side->points.size(); ++i)
        if (!side->points[i].heading_deg)
          throw Error((side == &refs ? dir / "database.csv" : dir / "queries.csv").string() + ": " +
                      side->images[i].filename().string() + " has no heading, which --heading-threshold needs");
  }
  fill_geo_ground_truth(dataset, DatasetPositions{std::move(queries.points), std::move(refs.points)},
                        options.positive_radius_m.value_or(kGeoDefaultPositiveRadiusM), options,
                        "GPS projected with GeographicLib");
  dataset.ref_images = std::move(refs.images);
  dataset.query_images = std::move(queries.images);
  dataset.num_refs = dataset.ref_images.size();
  dataset.num_queries = dataset.query_images.size();
}

}  // namespace

bool has_gps_csv_files(const fs::path& dir) {
  return entry_exists(dir / "database.csv") && entry_exists(dir / "queries.csv");
}

DatasetLayout gps_csv_layout() {
  return {"gps-csv",
          "GPS positions per image, projected to UTM (GeographicLib): positives within --positive-radius (25 m), "
          "optionally --heading-threshold",
          "database.csv and queries.csv (name,lat,lon[,heading]) with the images in database/ and queries/",
          has_gps_csv_files,
          load_gps_csv,
          {GroundTruthFlag::kPositiveRadius, GroundTruthFlag::kSoftRadius, GroundTruthFlag::kHeadingThreshold}};
}

}  // namespace vprbench
