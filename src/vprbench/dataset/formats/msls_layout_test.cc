// The MSLS layout: a small hand-made city (CSVs and tiny images written here) loads to the positives worked
// out by hand, --msls-subset keeps the right queries, and bad CSVs give one line naming the file and line.
#include <gtest/gtest.h>

#include <fstream>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/dataset/dataset_layouts.h"
#include "vprbench/testing/blank_png.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::error_of;
using testing::TempDir;

// A city around 320000 E, 5810000 N. Offsets in metres:
//   database  dbA (0,0)  dbB (20,0)  dbC (0,26)  dbD (500,500, a panorama: left out)  dbE (515,500)
//   queries   qA (0,0) day Forward   qB (10,10) night Sideways   qC (1000,0) day Backward
//             qD (500,500) night Forward
// Refs after leaving out dbD: 0 dbA, 1 dbB, 2 dbC, 3 dbE. Within 25 m: qA -> 0 1 (dbC is 26 away);
// qB -> 0 1 (14.1 each) 2 (sqrt(100+256) = 18.9); qC -> none; qD -> 3 (15; dbD would be 0 but is a pano).
// Within 15 m: qA -> 0; qB -> 0 1; qC -> none; qD -> 3 (exactly 15).
void write_msls_file(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

// Columns in an order of our own (they are read by header name), pandas' unnamed index first.
fs::path write_msls_city(const fs::path& root) {
  const fs::path city = root / "train_val" / "melbourne";
  write_msls_file(city / "database" / "postprocessed.csv",
                  ",key,unique_cluster,northing,view_direction,easting,night,control_panel\n"
                  "0,dbA,1,5810000,Forward,320000,False,False\n"
                  "1,dbB,1,5810000,Forward,320020,False,False\n"
                  "2,dbC,2,5810026,Backward,320000,False,False\n"
                  "3,dbD,3,5810500,Forward,320500,False,False\n"
                  "4,dbE,3,5810500.0,Sideways,320515.0,True,False\n");
  write_msls_file(city / "database" / "raw.csv",
                  ",key,lon,lat,ca,captured_at,pano\n0,dbA,144.9,-37.8,0,0,False\n1,dbB,144.9,-37.8,0,0,False\n"
                  "2,dbC,144.9,-37.8,0,0,False\n3,dbD,144.9,-37.8,0,0,True\n4,dbE,144.9,-37.8,0,0,False\n");
  write_msls_file(city / "query" / "postprocessed.csv",
                  ",key,easting,northing,night,view_direction\n"
                  "0,qA,320000,5810000,False,Forward\n"
                  "1,qB,320010,5810010,True,Sideways\n"
                  "2,qC,321000,5810000,False,Backward\n"
                  "3,qD,320500,5810500,True,Forward\n");
  return city;
}

DatasetLoadOptions msls_options(const std::string& subset, std::optional<double> radius = std::nullopt) {
  DatasetLoadOptions options;
  options.msls_subset = subset;
  options.positive_radius_m = radius;
  return options;
}

// --soft-radius 30 (positives within 25 m): qA's dbC (26 m) is soft; qB's three refs are all positives, qD's dbE
// too. Database positions keep raw.csv's lat/lon (Melbourne: UTM 55H) and compass angle; the queries have no
// raw.csv, so only their metres.
TEST(MslsLayout, SoftRadiusAndPositions) {
  TempDir dir;
  const fs::path city = write_msls_city(dir.path());
  DatasetLoadOptions options;
  options.soft_radius_m = 30;
  const Dataset d = load_dataset(city, options);
  EXPECT_EQ(d.ground_truth.refs, (std::vector<std::vector<int>>{{0, 1}, {0, 1, 2}, {}, {3}}));
  EXPECT_EQ(d.ground_truth.soft_refs, (std::vector<std::vector<int>>{{2}, {}, {}, {}}));
  options.soft_radius_m = 20;
  EXPECT_EQ(error_of([&] { load_dataset(city, options); }),
            "--soft-radius: 20 m must be more than the positive radius (25 m)");
  ASSERT_TRUE(d.positions);
  ASSERT_EQ(d.positions->refs.size(), 4u);
  const ImagePosition& dbE = d.positions->refs[3];
  EXPECT_DOUBLE_EQ(dbE.utm_east, 320515.0);
  EXPECT_DOUBLE_EQ(dbE.utm_north, 5810500.0);
  EXPECT_EQ(dbE.utm_zone, 55);
  EXPECT_EQ(dbE.utm_letter, "H");
  EXPECT_DOUBLE_EQ(*dbE.lat_deg, -37.8);
  EXPECT_DOUBLE_EQ(*dbE.heading_deg, 0.0);
  EXPECT_FALSE(d.positions->queries[0].utm_zone);
  EXPECT_DOUBLE_EQ(d.positions->queries[1].utm_east, 320010.0);
}

TEST(MslsLayout, CityGroundTruthEqualsTheHandComputation) {
  TempDir dir;
  const fs::path city = write_msls_city(dir.path());
  EXPECT_EQ(detect_dataset_layout(city).name, "msls");
  const Dataset dataset = load_dataset(city);
  EXPECT_EQ(dataset.layout, "msls");
  EXPECT_EQ(dataset.name, "melbourne");
  EXPECT_EQ(dataset.num_refs, 4u);  // dbD, a panorama, is left out
  EXPECT_EQ(dataset.num_queries, 4u);
  EXPECT_EQ(dataset.ground_truth.refs, (std::vector<std::vector<int>>{{0, 1}, {0, 1, 2}, {}, {3}}));
  EXPECT_FALSE(dataset.has_images());
  EXPECT_EQ(load_dataset(city, msls_options("", 15.0)).ground_truth.refs,
            (std::vector<std::vector<int>>{{0}, {0, 1}, {}, {3}}));
}

TEST(MslsLayout, SubsetsKeepTheQueriesOfOneKind) {
  TempDir dir;
  const fs::path city = write_msls_city(dir.path());
  using Rows = std::vector<std::vector<int>>;
  EXPECT_EQ(load_dataset(city, msls_options("all")).ground_truth.refs, (Rows{{0, 1}, {0, 1, 2}, {}, {3}}));
  EXPECT_EQ(load_dataset(city, msls_options("night")).ground_truth.refs, (Rows{{0, 1, 2}, {3}}));  // qB qD
  EXPECT_EQ(load_dataset(city, msls_options("day")).ground_truth.refs, (Rows{{0, 1}, {}}));        // qA qC
  EXPECT_EQ(load_dataset(city, msls_options("Sideways")).ground_truth.refs, (Rows{{0, 1, 2}}));    // qB
  EXPECT_EQ(load_dataset(city, msls_options("forward")).ground_truth.refs, (Rows{{0, 1}, {3}}));   // qA qD
  EXPECT_EQ(load_dataset(city, msls_options("backward")).ground_truth.refs, (Rows{{}}));           // qC
  EXPECT_EQ(load_dataset(city, msls_options("night")).num_refs, 4u);  // the map is never filtered
  EXPECT_EQ(error_of([&] { load_dataset(city, msls_options("dusk")); }),
            "--msls-subset: unknown subset \"dusk\" (known: all, night, day, sideways, forward, backward)");
}

TEST(MslsLayout, ImagesAreKeyDotJpgUnderImages) {
  TempDir dir;
  const fs::path city = write_msls_city(dir.path());
  for (const char* key : {"dbA", "dbB", "dbC", "dbE"}) {
    fs::create_directories(city / "database" / "images");
    testing::write_blank_png(city / "database" / "images" / (std::string(key) + ".jpg"), 4, 4);
  }
  EXPECT_EQ(error_of([&] { load_dataset(city); }),
            (city / "query" / "images" / "qA.jpg").string() + ": image of a key listed in postprocessed.csv not found");
  for (const char* key : {"qA", "qB", "qC", "qD"}) {
    fs::create_directories(city / "query" / "images");
    testing::write_blank_png(city / "query" / "images" / (std::string(key) + ".jpg"), 4, 4);
  }
  const Dataset dataset = load_dataset(city, msls_options("night"));
  ASSERT_TRUE(dataset.has_images());
  EXPECT_EQ(dataset.ref_images,
            (std::vector<fs::path>{city / "database/images/dbA.jpg", city / "database/images/dbB.jpg",
                                   city / "database/images/dbC.jpg", city / "database/images/dbE.jpg"}));
  EXPECT_EQ(dataset.query_images, (std::vector<fs::path>{city / "query/images/qB.jpg", city / "query/images/qD.jpg"}));
}

TEST(MslsLayout, BadCsvsNameTheFileAndTheLine) {
  TempDir dir;
  const fs::path city = write_msls_city(dir.path());
  const fs::path q = city / "query" / "postprocessed.csv";
  auto error_with = [&](const std::string& text) {
    write_msls_file(q, text);
    return error_of([&] { load_dataset(city); });
  };
  EXPECT_EQ(error_with(",key,easting,night,view_direction\n0,qA,320000,False,Forward\n"),
            q.string() + ": no column 'northing' in the header");
  EXPECT_EQ(error_with(",key,easting,northing,night,view_direction\n0,qA,east,5810000,False,Forward\n"),
            q.string() + ": line 2: easting 'east' is not a finite number");
  EXPECT_EQ(error_with(",key,easting,northing,night,view_direction\n0,qA,320000,5810000,maybe,Forward\n"),
            q.string() + ": line 2: night 'maybe' is not True or False");
  EXPECT_EQ(error_with(",key,easting,northing,night,view_direction\n0,qA,320000,5810000,False\n"),
            q.string() + ": line 2 has 5 fields, the header 6");
  EXPECT_EQ(error_with(",key,easting,northing,night,view_direction\n0,qA,320000,5810000,False,Forward\n\n"
                       "1,qA,320000,5810000,False,Forward\n"),
            q.string() + ": key qA appears twice (lines 2 and 4)");
  EXPECT_EQ(error_with(""), q.string() + ": empty file (expected a header line)");
  EXPECT_EQ(error_with(",key,easting,northing,night,view_direction\n0,../qA,320000,5810000,False,Forward\n"),
            q.string() + ": line 2: key '../qA' is not an image name (images are images/<key>.jpg)");
  EXPECT_EQ(error_with(",key,easting,northing,night,view_direction\n"),
            q.string() + ": no query images (after leaving out panoramas)");
  // raw.csv must cover every key of postprocessed.csv.
  write_msls_city(dir.path());
  write_msls_file(city / "database" / "raw.csv", ",key,pano\n0,dbA,False\n");
  EXPECT_EQ(error_of([&] { load_dataset(city); }),
            (city / "database" / "raw.csv").string() + ": no row for key dbB of postprocessed.csv");
  // A city with only one side is named.
  fs::remove_all(city / "database");
  EXPECT_EQ(detect_dataset_layout(city).name, "msls");
  EXPECT_EQ(error_of([&] { load_dataset(city); }), (city / "database" / "postprocessed.csv").string() +
                                                       ": not found (an MSLS city has database/ and query/ CSVs)");
}

// The text after "x hog: " on the run's progress line: its metrics.
std::string msls_run_metrics(const std::string& text) {
  const auto at = text.find(" x hog: ");
  if (at == std::string::npos) return "(no run line)";
  return text.substr(at + 8, text.find(" (", at) - at - 8);
}

TEST(MslsLayout, CorridorAsAnMslsCityGivesTheTemplateMetrics) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  // Corridor's ground truth is refs i-2..i+2 for query i (checked below through the metrics). Planted UTM:
  // ref j at (10 j, 0), query i at (10 i + 1, 0): |10 (j - i) - 1| <= 25 exactly for j - i in -2..2.
  TempDir dir;
  const fs::path city = dir.path() / "train_val" / "corridor";
  std::string db = ",key,easting,northing,night,view_direction\n", q = db;
  fs::create_directories(city / "database" / "images");
  fs::create_directories(city / "query" / "images");
  for (int i = 0; i < 111; ++i) {
    const std::string n = std::to_string(i);
    db.append(n + ",r" + n + "," + std::to_string(500000 + 10 * i) + ",4000000,False,Forward\n");
    q.append(n + ",q" + n + "," + std::to_string(500001 + 10 * i) + ",4000000,False,Forward\n");
    fs::create_symlink(corridor / "ref" / (n + ".jpg"),
                       city / "database" / "images" / (std::string("r").append(n).append(".jpg")));
    fs::create_symlink(corridor / "query" / (n + ".jpg"),
                       city / "query" / "images" / (std::string("q").append(n).append(".jpg")));
  }
  write_msls_file(city / "database" / "postprocessed.csv", db);
  write_msls_file(city / "query" / "postprocessed.csv", q);
  auto eval = [&](const fs::path& dataset, const std::string& out) {
    const auto run = testing::run_cli_with_stdout("eval --dataset " + dataset.string() + " --technique hog --out " +
                                                      (dir.path() / out).string() + " --bootstrap 0 --no-report",
                                                  dir.path());
    EXPECT_EQ(run.status, 0) << run.err;
    return msls_run_metrics(run.out + run.err);
  };
  const std::string template_metrics = eval(corridor, "template");
  EXPECT_NE(template_metrics.find("R@1 "), std::string::npos) << template_metrics;
  EXPECT_EQ(eval(city, "msls"), template_metrics);
}

}  // namespace
}  // namespace vprbench
