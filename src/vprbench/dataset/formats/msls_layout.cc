// Mapillary Street-level Sequences (MSLS): one city folder train_val/<city>/ with database/ and query/,
// each holding postprocessed.csv (key, easting, northing, night, view_direction, ... read by header name),
// optionally raw.csv (key, lon, lat, ..., pano) and images/<key>.jpg. Positives are database images within
// 25 m in UTM (--positive-radius), as mapillary_sls's radius_neighbors gives them; --msls-subset keeps the
// queries of one kind.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>

#include "vprbench/core/error.h"
#include "vprbench/dataset/formats/entries.h"
#include "vprbench/dataset/image_position.h"
#include "vprbench/dataset/radius_positives.h"
#include "vprbench/io/text_fields.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

constexpr double kMslsPositiveRadiusM = 25.0;  // mapillary_sls's posDistThr

struct MslsRow {
  std::string key;
  PlanarPoint utm;
  bool night = false;
  std::string view_direction;  // Forward, Backward, Sideways
  bool pano = false;           // from raw.csv, when it exists
  // From raw.csv's lat, lon and ca (compass angle) columns, where it has them: kept on the Dataset.
  std::optional<double> lat, lon, heading;
};

std::string msls_lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// A readable postprocessed.csv on either side: a `query` that is a link loop or a file is the template's to
// name, not MSLS's.
bool msls_csv_present(const fs::path& file) {
  std::error_code ec;
  return fs::is_regular_file(fs::status(file, ec)) && !ec;
}

bool has_msls_csv(const fs::path& dir) {
  return msls_csv_present(dir / "database" / "postprocessed.csv") ||
         msls_csv_present(dir / "query" / "postprocessed.csv");
}

// A CSV of simple fields (no quoting, as MSLS writes them) as a header and rows; pandas' unnamed index
// column is kept like any other.
struct MslsTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> line_of_row;
};

MslsTable msls_read_table(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open file");
  MslsTable table;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim_field(line).empty()) continue;
    std::vector<std::string> fields = split_fields(line);
    for (auto& f : fields) f = std::string(trim_field(f));
    if (table.header.empty()) {
      if (!fields.empty() && fields[0].rfind("\xEF\xBB\xBF", 0) == 0) fields[0].erase(0, 3);  // a UTF-8 BOM
      table.header = std::move(fields);
      continue;
    }
    if (fields.size() != table.header.size())
      throw Error(file.string() + ": line " + std::to_string(line_no) + " has " + std::to_string(fields.size()) +
                  " fields, the header " + std::to_string(table.header.size()));
    table.rows.push_back(std::move(fields));
    table.line_of_row.push_back(line_no);
  }
  if (table.header.empty()) throw Error(file.string() + ": empty file (expected a header line)");
  return table;
}

std::size_t msls_column(const fs::path& file, const MslsTable& table, const std::string& name) {
  for (std::size_t i = 0; i < table.header.size(); ++i)
    if (table.header[i] == name) return i;
  throw Error(file.string() + ": no column '" + name + "' in the header");
}

bool msls_bool(const fs::path& file, std::size_t line, const std::string& column, const std::string& text) {
  const std::string v = msls_lower(text);
  if (v == "true" || v == "1" || v == "1.0") return true;
  if (v == "false" || v == "0" || v == "0.0") return false;
  throw Error(file.string() + ": line " + std::to_string(line) + ": " + column + " '" + text +
              "' is not True or False");
}

double msls_number(const fs::path& file, std::size_t line, const std::string& column, const std::string& text) {
  const auto v = parse_number(text);
  if (!v || !std::isfinite(*v))
    throw Error(file.string() + ": line " + std::to_string(line) + ": " + column + " '" + text +
                "' is not a finite number");
  return *v;
}

// One side (database/ or query/): its postprocessed.csv, with raw.csv's pano flag where raw.csv exists.
std::vector<MslsRow> msls_read_side(const fs::path& side_dir) {
  const fs::path file = side_dir / "postprocessed.csv";
  if (!entry_exists(file)) throw Error(file.string() + ": not found (an MSLS city has database/ and query/ CSVs)");
  const MslsTable table = msls_read_table(file);
  const std::size_t key = msls_column(file, table, "key"), east = msls_column(file, table, "easting"),
                    north = msls_column(file, table, "northing"), night = msls_column(file, table, "night"),
                    view = msls_column(file, table, "view_direction");
  std::vector<MslsRow> rows;
  std::map<std::string, std::size_t> line_of_key;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& f = table.rows[i];
    const std::size_t line = table.line_of_row[i];
    MslsRow row;
    row.key = f[key];
    if (row.key.empty() || row.key.find_first_of("/\\") != std::string::npos || row.key == "." || row.key == "..")
      throw Error(file.string() + ": line " + std::to_string(line) + ": key '" + row.key +
                  "' is not an image name (images are images/<key>.jpg)");
    if (const auto [it, fresh] = line_of_key.emplace(row.key, line); !fresh)
      throw Error(file.string() + ": key " + row.key + " appears twice (lines " + std::to_string(it->second) + " and " +
                  std::to_string(line) + ")");
    row.utm = PlanarPoint{.east = msls_number(file, line, "easting", f[east]),
                          .north = msls_number(file, line, "northing", f[north])};
    row.night = msls_bool(file, line, "night", f[night]);
    row.view_direction = f[view];
    rows.push_back(std::move(row));
  }
  const fs::path raw = side_dir / "raw.csv";
  if (entry_exists(raw)) {
    const MslsTable raw_table = msls_read_table(raw);
    const std::size_t raw_key = msls_column(raw, raw_table, "key"), pano = msls_column(raw, raw_table, "pano");
    const auto optional_column = [&](const std::string& name) -> std::optional<std::size_t> {
      for (std::size_t i = 0; i < raw_table.header.size(); ++i)
        if (raw_table.header[i] == name) return i;
      return std::nullopt;
    };
    const auto lat = optional_column("lat"), lon = optional_column("lon"), ca = optional_column("ca");
    std::map<std::string, std::size_t> raw_row_of_key;
    for (std::size_t i = 0; i < raw_table.rows.size(); ++i) raw_row_of_key[raw_table.rows[i][raw_key]] = i;
    for (auto& row : rows) {
      const auto it = raw_row_of_key.find(row.key);
      if (it == raw_row_of_key.end())
        throw Error(raw.string() + ": no row for key " + row.key + " of " + file.filename().string());
      const auto& f = raw_table.rows[it->second];
      const std::size_t line = raw_table.line_of_row[it->second];
      row.pano = msls_bool(raw, line, "pano", f[pano]);
      if (lat && lon) {
        row.lat = msls_number(raw, line, "lat", f[*lat]);
        row.lon = msls_number(raw, line, "lon", f[*lon]);
        if (!(std::fabs(*row.lat) <= 90.0 && std::fabs(*row.lon) <= 180.0))
          throw Error(raw.string() + ": line " + std::to_string(line) + ": lat/lon out of range");
      }
      if (ca) row.heading = msls_number(raw, line, "ca", f[*ca]);
    }
  }
  return rows;
}

// --msls-subset: which queries to keep. The values are mapillary_sls's: night is True/False, view_direction
// is Forward, Backward or Sideways (compared without case).
bool msls_keep_query(const MslsRow& row, const std::string& subset) {
  if (subset.empty() || subset == "all") return true;
  if (subset == "night") return row.night;
  if (subset == "day") return !row.night;
  return msls_lower(row.view_direction) == subset;
}

void load_msls(const fs::path& dir, const DatasetLoadOptions& options, Dataset& dataset) {
  const std::string subset = msls_lower(options.msls_subset);
  if (!(subset.empty() || subset == "all" || subset == "night" || subset == "day" || subset == "sideways" ||
        subset == "forward" || subset == "backward"))
    throw Error("--msls-subset: unknown subset \"" + options.msls_subset +
                "\" (known: all, night, day, sideways, forward, backward)");
  // Panoramas are left out on both sides, as mapillary_sls does by default (exclude_panos).
  std::vector<MslsRow> db, queries;
  for (auto& row : msls_read_side(dir / "database"))
    if (!row.pano) db.push_back(std::move(row));
  for (auto& row : msls_read_side(dir / "query"))
    if (!row.pano && msls_keep_query(row, subset)) queries.push_back(std::move(row));
  const fs::path db_csv = dir / "database" / "postprocessed.csv", q_csv = dir / "query" / "postprocessed.csv";
  if (db.empty()) throw Error(db_csv.string() + ": no database images (after leaving out panoramas)");
  if (queries.empty())
    throw Error(q_csv.string() + ": no query images" +
                (subset.empty() || subset == "all" ? std::string(" (after leaving out panoramas)")
                                                   : " in --msls-subset " + subset));

  // Positions: easting/northing as postprocessed.csv gives them (the ground truth's), zone and band from raw.csv's
  // lat/lon where it has them.
  const auto msls_position = [](const MslsRow& row) {
    ImagePosition p;
    p.utm_east = row.utm.east;
    p.utm_north = row.utm.north;
    if (row.lat && row.lon) {
      const ImagePosition wgs = position_of_wgs84(*row.lat, *row.lon);
      p.utm_zone = wgs.utm_zone;
      p.utm_letter = wgs.utm_letter;
      p.lat_deg = row.lat;
      p.lon_deg = row.lon;
    }
    p.heading_deg = row.heading;
    return p;
  };
  DatasetPositions positions;
  std::vector<fs::path> ref_images, query_images;
  for (const auto& row : db) {
    positions.refs.push_back(msls_position(row));
    ref_images.push_back(dir / "database" / "images" / (row.key + ".jpg"));
  }
  for (const auto& row : queries) {
    positions.queries.push_back(msls_position(row));
    query_images.push_back(dir / "query" / "images" / (row.key + ".jpg"));
  }
  // Images are all there or all absent (the metadata alone serves precomputed techniques).
  std::error_code ec;
  if (fs::is_regular_file(ref_images.front(), ec) || fs::is_regular_file(query_images.front(), ec)) {
    for (const auto* side : {&ref_images, &query_images})
      for (const auto& path : *side)
        if (!fs::is_regular_file(path, ec))
          throw Error(path.string() + ": image of a key listed in postprocessed.csv not found");
    dataset.ref_images = std::move(ref_images);
    dataset.query_images = std::move(query_images);
  }
  dataset.num_refs = db.size();
  dataset.num_queries = queries.size();
  // mapillary_sls's positives are by distance alone: the layout's flags refuse --heading-threshold.
  fill_geo_ground_truth(dataset, std::move(positions), options.positive_radius_m.value_or(kMslsPositiveRadiusM),
                        options, "");
  dataset.ground_truth_report = {};
  dataset.ground_truth_report.file = q_csv;
}

}  // namespace

DatasetLayout msls_layout() {
  return {"msls",
          "Mapillary Street-level Sequences, one city: positives within 25 m in UTM (--positive-radius), "
          "--msls-subset night|day|sideways|forward|backward",
          "database/postprocessed.csv and query/postprocessed.csv (train_val/<city>), images optional under "
          "{database,query}/images/<key>.jpg",
          has_msls_csv,
          load_msls,
          {GroundTruthFlag::kPositiveRadius, GroundTruthFlag::kSoftRadius, GroundTruthFlag::kMslsSubset}};
}

}  // namespace vprbench
