// The field's layouts: gmberton, frame-aligned traversals, GPS CSV, soft ground truth, and the
// detection that keeps them apart from each other and from the VPR-Bench template. Oracles are hand-worked.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "vprbench/dataset/dataset.h"
#include "vprbench/dataset/dataset_layouts.h"
#include "vprbench/dataset/gmberton_names.h"
#include "vprbench/dataset/image_search.h"
#include "vprbench/dataset/radius_positives.h"
#include "vprbench/dataset/utm_projection.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::error_of;
using testing::TempDir;
using testing::write_text;

bool geo_contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// An empty file is enough: layouts read names, not pixels.
void geo_touch(const fs::path& file) {
  fs::create_directories(file.parent_path());
  write_text(file, "");
}

std::string gm_name(double east, double north) {
  return "@" + std::to_string(east) + "@" + std::to_string(north) + "@17@T@40.0@-80.0@@@@@@@@.jpg";
}

TEST(GmbertonNames, ParsesTheFirstTwoFields) {
  const auto p = utm_of_gmberton_name("x/@0585184.84@4477300.75@17@T@40.44@-79.99@@@@@@@@.jpg");
  EXPECT_DOUBLE_EQ(p.east, 585184.84);
  EXPECT_DOUBLE_EQ(p.north, 4477300.75);
  const auto short_name = utm_of_gmberton_name("@1@2@.png");
  EXPECT_DOUBLE_EQ(short_name.east, 1.0);
  EXPECT_DOUBLE_EQ(short_name.north, 2.0);
}

TEST(GmbertonNames, BadNamesGiveOneLineNamingTheFile) {
  for (const std::string name : {"plain.jpg", "@12.jpg", "@abc@5@.jpg", "@5@nan@.jpg", "@@5@.jpg"}) {
    const std::string e = error_of([&] { utm_of_gmberton_name(fs::path("d") / name); });
    EXPECT_TRUE(geo_contains(e, (fs::path("d") / name).string())) << e;
    EXPECT_TRUE(geo_contains(e, "@utm_east@utm_north")) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_TRUE(geo_contains(error_of([] { utm_of_gmberton_name("@abc@5@.jpg"); }), "utm_east field \"abc\""));
  EXPECT_TRUE(geo_contains(error_of([] { utm_of_gmberton_name("@5@x@.jpg"); }), "utm_north field \"x\""));
}

TEST(RadiusPositives, HandMadeUtmPoints) {
  // Around a real UTM position (~1e6 m), where float32 steps are ~6 cm: refs at 0, 24.99, 25.0, 25.01 and
  // 30 m east of the query, and one 20 m north-east (hypot(12,16) = 20).
  const double e0 = 585184.0, n0 = 4477300.0;
  const std::vector<PlanarPoint> refs = {{e0, n0},         {e0 + 24.99, n0}, {e0 + 25.0, n0},
                                         {e0 + 25.01, n0}, {e0 + 30, n0},    {e0 + 12, n0 + 16}};
  const std::vector<PlanarPoint> queries = {{e0, n0}, {e0 + 1000, n0 + 1000}, {e0 + 30, n0 + 5}};
  const auto gt = refs_within_radius(refs, queries, 25.0);
  ASSERT_EQ(gt.size(), 3u);
  EXPECT_EQ(gt[0], (std::vector<int>{0, 1, 2, 5}));  // 25.0 exactly is in (<=, as scikit-learn), 25.01 is out
  EXPECT_TRUE(gt[1].empty());                        // far from everything: no positive
  // From (30, 5): ref 4 at 5 m, ref 3 at hypot(4.99, 5), ref 2 at hypot(5, 5), ref 1 at hypot(5.01, 5),
  // ref 0 at hypot(30, 5) = 30.4 (out), ref 5 at hypot(18, 11) = 21.1.
  EXPECT_EQ(gt[2], (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(refs_within_radius(refs, queries, 5.0)[2], (std::vector<int>{4}));
}

TEST(RadiusPositives, WideSetKeepsTheBoundaryExact) {
  // 400 km across: centred coordinates reach 200 km, where a float32 step is 1.6 cm, yet 24.999 m is in and
  // 25.001 m out at both ends.
  const std::vector<PlanarPoint> refs = {{300000, 4000000}, {700000, 4000000}};
  const std::vector<PlanarPoint> queries = {
      {300024.999, 4000000}, {300025.001, 4000000}, {699975.001, 4000000}, {699974.999, 4000000}};
  EXPECT_EQ(refs_within_radius(refs, queries, 25.0), (std::vector<std::vector<int>>{{0}, {}, {1}, {}}));
}

TEST(RadiusPositives, HeadingThresholdWrapsAround) {
  EXPECT_DOUBLE_EQ(heading_difference_deg(350, 10), 20);
  EXPECT_DOUBLE_EQ(heading_difference_deg(10, 350), 20);
  EXPECT_DOUBLE_EQ(heading_difference_deg(0, 180), 180);
  EXPECT_DOUBLE_EQ(heading_difference_deg(720 + 5, 0), 5);
  const std::vector<PlanarPoint> refs = {{0, 0, 355.0}, {0, 0, 100.0}, {0, 0, std::nullopt}};
  const std::vector<PlanarPoint> queries = {{1, 1, 5.0}};
  EXPECT_EQ(refs_within_radius(refs, queries, 25, 30.0)[0], (std::vector<int>{0}));
  EXPECT_EQ(refs_within_radius(refs, queries, 25)[0], (std::vector<int>{0, 1, 2}));
}

TEST(RadiusPositives, RefsBeyondIsTheDifference) {
  EXPECT_EQ(refs_beyond({{0, 1, 2, 5}, {}}, {{1, 5}, {}}), (std::vector<std::vector<int>>{{0, 2}, {}}));
}

TEST(ImageSearch, ImagesPathsFileGivesTheOrder) {
  TempDir dir;
  const fs::path db = dir.path() / "database";
  for (const char* n : {"b.jpg", "a.jpg", "sub/c.png"}) geo_touch(db / n);
  // Without a list: recursive, sorted by path, hidden entries and non-images skipped.
  geo_touch(db / ".hidden.jpg");
  geo_touch(db / "notes.txt");
  auto found = list_images_like_vpr_methods_evaluation(db);
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0], db / "a.jpg");
  EXPECT_EQ(found[1], db / "b.jpg");
  EXPECT_EQ(found[2], db / "sub/c.png");
  // With database_images_paths.txt: its order, relative to the folder.
  write_text(dir.path() / "database_images_paths.txt", "sub/c.png\nb.jpg\na.jpg\n");
  found = list_images_like_vpr_methods_evaluation(db);
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0], db / "sub/c.png");
  EXPECT_EQ(found[1], db / "b.jpg");
  EXPECT_EQ(found[2], db / "a.jpg");
  write_text(dir.path() / "database_images_paths.txt", "a.jpg\nmissing.jpg\n");
  const std::string e = error_of([&] { list_images_like_vpr_methods_evaluation(db); });
  EXPECT_TRUE(geo_contains(e, "database_images_paths.txt: lists")) << e;
  EXPECT_TRUE(geo_contains(e, "missing.jpg")) << e;
}

TEST(ImageSearch, FrameOrderIsNumericForIntegerNames) {
  TempDir dir;
  for (const char* n : {"10.png", "2.png", "1.png"}) geo_touch(dir.path() / "a" / n);
  const auto a = list_images_in_frame_order(dir.path() / "a");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].filename(), "1.png");
  EXPECT_EQ(a[1].filename(), "2.png");
  EXPECT_EQ(a[2].filename(), "10.png");
  for (const char* n : {"f_002.png", "f_010.png", "f_001.png"}) geo_touch(dir.path() / "b" / n);
  const auto b = list_images_in_frame_order(dir.path() / "b");
  EXPECT_EQ(b[0].filename(), "f_001.png");
  EXPECT_EQ(b[2].filename(), "f_010.png");
}

fs::path make_gmberton(const fs::path& root) {
  // Refs 0..3 at 0, 10, 40, 100 m east; query 0 at 5 m (refs 0, 1), query 1 at 500 m (none), query 2 at 45 m (ref 2).
  const double e0 = 400000, n0 = 5000000;
  const double ref_east[] = {0, 10, 40, 100}, query_east[] = {5, 500, 45};
  for (int i = 0; i < 4; ++i) geo_touch(root / "database" / ("r" + std::to_string(i)) / gm_name(e0 + ref_east[i], n0));
  for (int i = 0; i < 3; ++i) geo_touch(root / "queries" / ("q" + std::to_string(i)) / gm_name(e0 + query_east[i], n0));
  return root;
}

TEST(GmbertonLayout, LoadsAndFindsPositivesInUtm) {
  TempDir dir;
  const auto d = load_dataset(make_gmberton(dir.path() / "set"));
  EXPECT_EQ(d.layout, "gmberton");
  EXPECT_EQ(d.num_refs, 4u);
  EXPECT_EQ(d.num_queries, 3u);
  EXPECT_EQ(d.ground_truth.refs, (std::vector<std::vector<int>>{{0, 1}, {}, {2}}));
  EXPECT_TRUE(d.ground_truth.soft_refs.empty());
  DatasetLoadOptions options;
  options.positive_radius_m = 50;
  options.soft_radius_m = 100;
  const auto wide = load_dataset(dir.path() / "set", options);
  EXPECT_EQ(wide.ground_truth.refs, (std::vector<std::vector<int>>{{0, 1, 2}, {}, {0, 1, 2}}));
  EXPECT_EQ(wide.ground_truth.soft_refs, (std::vector<std::vector<int>>{{3}, {}, {3}}));
  options.soft_radius_m = 20;
  EXPECT_TRUE(geo_contains(error_of([&] { load_dataset(dir.path() / "set", options); }), "--soft-radius"));
}

TEST(GmbertonLayout, BadNameIsOneLine) {
  TempDir dir;
  make_gmberton(dir.path() / "set");
  geo_touch(dir.path() / "set/queries/q9/@12@north@.jpg");
  const std::string e = error_of([&] { load_dataset(dir.path() / "set"); });
  EXPECT_TRUE(geo_contains(e, "@12@north@.jpg: image name is not gmberton's")) << e;
  EXPECT_TRUE(geo_contains(e, "utm_north field \"north\"")) << e;
}

TEST(FrameAlignedLayout, PositivesAreTheWindow) {
  TempDir dir;
  for (int i = 0; i < 5; ++i) {
    geo_touch(dir.path() / "set/ref" / (std::to_string(i) + ".png"));
    geo_touch(dir.path() / "set/query" / (std::to_string(i) + ".png"));
  }
  const std::string e = error_of([&] { load_dataset(dir.path() / "set"); });
  EXPECT_TRUE(geo_contains(e, "--frame-tolerance")) << e;
  EXPECT_TRUE(geo_contains(e, "no ground-truth file")) << e;
  DatasetLoadOptions options;
  options.frame_tolerance = 1;
  auto d = load_dataset(dir.path() / "set", options);
  EXPECT_EQ(d.layout, "frame-aligned");
  EXPECT_EQ(d.ground_truth.refs, (std::vector<std::vector<int>>{{0, 1}, {0, 1, 2}, {1, 2, 3}, {2, 3, 4}, {3, 4}}));
  options.soft_tolerance_frames = 2;
  d = load_dataset(dir.path() / "set", options);
  EXPECT_EQ(d.ground_truth.soft_refs, (std::vector<std::vector<int>>{{2}, {3}, {0, 4}, {1}, {2}}));
  options.soft_tolerance_frames = 1;
  EXPECT_TRUE(geo_contains(error_of([&] { load_dataset(dir.path() / "set", options); }), "--soft-tolerance"));
  // Unequal lengths.
  options.soft_tolerance_frames.reset();
  geo_touch(dir.path() / "set/query/5.png");
  EXPECT_TRUE(geo_contains(error_of([&] { load_dataset(dir.path() / "set", options); }), "as many frames"));
}

TEST(FrameAlignedLayout, DatabaseQueriesWithoutAtNames) {
  TempDir dir;
  for (int i = 0; i < 3; ++i) {
    geo_touch(dir.path() / "set/database" / ("f" + std::to_string(i) + ".jpg"));
    geo_touch(dir.path() / "set/queries" / ("f" + std::to_string(i) + ".jpg"));
  }
  DatasetLoadOptions options;
  options.frame_tolerance = 0;
  const auto d = load_dataset(dir.path() / "set", options);
  EXPECT_EQ(d.layout, "frame-aligned");
  EXPECT_EQ(d.ground_truth.refs, (std::vector<std::vector<int>>{{0}, {1}, {2}}));
}

TEST(LayoutDetection, TemplateWithGroundTruthStaysTheTemplate) {
  TempDir dir;
  testing::make_dataset(dir.path() / "set", 3);
  EXPECT_EQ(load_dataset(dir.path() / "set").layout, "vprbench-template");
  DatasetLoadOptions options;
  options.frame_tolerance = 1;  // the ground-truth file decides: the flag does not apply, and is refused
  EXPECT_TRUE(geo_contains(error_of([&] { load_dataset(dir.path() / "set", options); }),
                           "--frame-tolerance does not apply to the vprbench-template layout"));
  options.format = "frame-aligned";  // forced
  EXPECT_EQ(load_dataset(dir.path() / "set", options).layout, "frame-aligned");
}

TEST(LayoutDetection, AmbiguousFolderNamesBothAndSuggestsFormat) {
  TempDir dir;
  // A template (query/, ref/, ground truth) that also holds a gmberton set.
  testing::make_dataset(dir.path() / "set", 2);
  make_gmberton(dir.path() / "set");
  const std::string e = error_of([&] { load_dataset(dir.path() / "set"); });
  EXPECT_TRUE(geo_contains(e, "ambiguous")) << e;
  EXPECT_TRUE(geo_contains(e, "vprbench-template and gmberton")) << e;
  EXPECT_TRUE(geo_contains(e, "--format")) << e;
  DatasetLoadOptions options;
  options.format = "gmberton";
  EXPECT_EQ(load_dataset(dir.path() / "set", options).layout, "gmberton");
}

TEST(LayoutDetection, DetectorsAreDisjointOnEachLayoutsOwnFolder) {
  TempDir dir;
  testing::make_dataset(dir.path() / "template", 2);
  make_gmberton(dir.path() / "gm");
  for (int i = 0; i < 2; ++i) geo_touch(dir.path() / "frames/ref" / (std::to_string(i) + ".png"));
  for (int i = 0; i < 2; ++i) geo_touch(dir.path() / "frames/query" / (std::to_string(i) + ".png"));
  geo_touch(dir.path() / "gps/database.csv");
  geo_touch(dir.path() / "gps/queries.csv");
  geo_touch(dir.path() / "gps/database/0.jpg");  // not '@': without the CSVs this would be frame-aligned
  geo_touch(dir.path() / "gps/queries/0.jpg");
  const std::pair<const char*, const char*> cases[] = {
      {"template", "vprbench-template"}, {"gm", "gmberton"}, {"frames", "frame-aligned"}, {"gps", "gps-csv"}};
  for (const auto& [folder, layout] : cases) {
    int accepted = 0;
    for (const auto& l : dataset_layouts()) accepted += l.detect(dir.path() / folder) ? 1 : 0;
    EXPECT_EQ(accepted, 1) << folder;
    EXPECT_EQ(detect_dataset_layout(dir.path() / folder).name, layout) << folder;
  }
}

fs::path make_gps(const fs::path& root) {
  // Baghdad (33.3, 44.4): UTM 38N 444140.54 3684706.36 (GeographicLib's UTMUPS example, and Snyder's series by
  // hand). 0.0001 degrees of latitude is ~11.1 m; 0.0003 is ~33.3 m.
  write_text(root / "database.csv",
             "name,lat,lon,heading\nr0.jpg,33.3,44.4,10\nr1.jpg,33.3001,44.4,200\n"
             "r2.jpg,33.3003,44.4,10\n");
  write_text(root / "queries.csv", "q0.jpg,33.3,44.4,350\n");
  for (const char* n : {"r0.jpg", "r1.jpg", "r2.jpg"}) geo_touch(root / "database" / n);
  geo_touch(root / "queries/q0.jpg");
  return root;
}

TEST(GpsCsvLayout, ProjectsToUtmAndFindsPositives) {
  TempDir dir;
  const auto root = make_gps(dir.path() / "set");
  const auto d = load_dataset(root);
  EXPECT_EQ(d.layout, "gps-csv");
  EXPECT_EQ(d.ground_truth.refs, (std::vector<std::vector<int>>{{0, 1}}));
  DatasetLoadOptions options;
  options.heading_threshold_deg = 30;  // |350 - 10| wraps to 20: in; 200 is 150 away: out
  EXPECT_EQ(load_dataset(root, options).ground_truth.refs, (std::vector<std::vector<int>>{{0}}));
  options.heading_threshold_deg.reset();
  options.positive_radius_m = 40;
  EXPECT_EQ(load_dataset(root, options).ground_truth.refs, (std::vector<std::vector<int>>{{0, 1, 2}}));
  options.positive_radius_m = 11.0;  // ref 1 is 11.09 m north: out
  EXPECT_EQ(load_dataset(root, options).ground_truth.refs, (std::vector<std::vector<int>>{{0}}));
  options.positive_radius_m = 11.2;
  EXPECT_EQ(load_dataset(root, options).ground_truth.refs, (std::vector<std::vector<int>>{{0, 1}}));
  options.soft_radius_m = 40;
  EXPECT_EQ(load_dataset(root, options).ground_truth.soft_refs, (std::vector<std::vector<int>>{{2}}));
}

TEST(GpsCsvLayout, KnownUtmCoordinate) {
  // GeographicLib's own UTMUPS example (Baghdad): 33.3 N 44.4 E is 38N 444140.54 3684706.36; Snyder's
  // series by hand (python3, no pyproj here) gives 444140.5449, 3684706.3556.
  const auto p = utm_of_wgs84(33.3, 44.4);
  EXPECT_EQ(p.zone, 38);
  EXPECT_TRUE(p.northp);
  EXPECT_NEAR(p.east, 444140.545, 0.005);
  EXPECT_NEAR(p.north, 3684706.356, 0.005);
  const auto south = utm_of_wgs84(-33.3, 44.4);  // the false northing of the southern hemisphere
  EXPECT_FALSE(south.northp);
  EXPECT_NEAR(south.north, 10000000.0 - 3684706.356, 0.005);
}

TEST(GpsCsvLayout, MixedZonesAndBadLinesAreOneLine) {
  TempDir dir;
  const auto root = make_gps(dir.path() / "set");
  write_text(root / "queries.csv", "q0.jpg,33.3,50.5\n");  // zone 39
  std::string e = error_of([&] { load_dataset(root); });
  EXPECT_TRUE(geo_contains(e, "queries.csv:1: in UTM zone 39N but")) << e;
  EXPECT_TRUE(geo_contains(e, "database.csv:2 is in 38N")) << e;
  write_text(root / "queries.csv", "q0.jpg,91,44.4\n");
  EXPECT_TRUE(geo_contains(error_of([&] { load_dataset(root); }), "queries.csv:1: lat is not a latitude"));
  write_text(root / "queries.csv", "q0.jpg,33.3\n");
  EXPECT_TRUE(geo_contains(error_of([&] { load_dataset(root); }), "queries.csv:1: expected name,lat,lon[,heading]"));
  write_text(root / "queries.csv", "nope.jpg,33.3,44.4\n");
  e = error_of([&] { load_dataset(root); });
  EXPECT_TRUE(geo_contains(e, "queries.csv:1: image")) << e;
  EXPECT_TRUE(geo_contains(e, "nope.jpg is not a file")) << e;
  write_text(root / "queries.csv", "q0.jpg,33.3,44.4\n");
  DatasetLoadOptions options;
  options.heading_threshold_deg = 30;
  EXPECT_TRUE(geo_contains(error_of([&] { load_dataset(root, options); }), "q0.jpg has no heading"));
}

}  // namespace
}  // namespace vprbench
