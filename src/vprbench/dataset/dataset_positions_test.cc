// Positions kept on the Dataset by the geo-tagged layouts (gmberton names, GPS CSV), gmberton's names written
// from them, and the loose --database/--queries folders. Oracles are hand-worked (gmberton's format_coord by
// hand, GeographicLib's Baghdad example for UTM, the MGRS band table).
#include <gtest/gtest.h>

#include <string>

#include "vprbench/dataset/dataset.h"
#include "vprbench/dataset/gmberton_names.h"
#include "vprbench/dataset/image_position.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::error_of;
using testing::TempDir;
using testing::write_text;

void pos_touch(const fs::path& file) {
  fs::create_directories(file.parent_path());
  write_text(file, "");
}

TEST(GmbertonNames, PositionFieldsAreReadWhereWellFormed) {
  const ImagePosition p =
      position_of_gmberton_name("db/@0549619.67@4181226.85@10@S@037.77542@-122.51192@pano@00@135@@@@201712@@.jpg");
  EXPECT_DOUBLE_EQ(p.utm_east, 549619.67);
  EXPECT_DOUBLE_EQ(p.utm_north, 4181226.85);
  EXPECT_EQ(p.utm_zone, 10);
  EXPECT_EQ(p.utm_letter, "S");
  EXPECT_DOUBLE_EQ(*p.lat_deg, 37.77542);
  EXPECT_DOUBLE_EQ(*p.lon_deg, -122.51192);
  EXPECT_DOUBLE_EQ(*p.heading_deg, 135);
  // Only east and north are required; the rest, empty or malformed, is unknown.
  const ImagePosition bare = position_of_gmberton_name("@1@2@.png");
  EXPECT_FALSE(bare.utm_zone);
  EXPECT_EQ(bare.utm_letter, "");
  EXPECT_FALSE(bare.lat_deg);
  EXPECT_FALSE(bare.heading_deg);
  const ImagePosition odd = position_of_gmberton_name("@1@2@zz@SS@north@@@@@.jpg");
  EXPECT_FALSE(odd.utm_zone);
  EXPECT_EQ(odd.utm_letter, "");
  EXPECT_FALSE(odd.lat_deg);
}

TEST(GmbertonNames, WrittenNameIsGmbertonsFormat) {
  ImagePosition p;
  p.utm_east = 549619.674;  // rounded to the centimetre
  p.utm_north = 4181226.851;
  p.utm_zone = 10;
  p.utm_letter = "S";
  p.lat_deg = 37.775424;
  p.lon_deg = -122.511916;
  p.heading_deg = 359.6;  // whole degrees, 360 wraps to 0
  EXPECT_EQ(gmberton_image_name(p, ".jpg"), "@0549619.67@4181226.85@10@S@037.77542@-0122.51192@@@000@@@@@@.jpg");
  p.heading_deg = -90;
  EXPECT_EQ(gmberton_image_name(p, ".png", "n7"),
            "@0549619.67@4181226.85@10@S@037.77542@-0122.51192@@@270@@@@@n7@.png");
  ImagePosition bare;  // a dbStruct's: metres only
  bare.utm_east = 1.0;
  bare.utm_north = 12345678.0;  // eight integer digits: more than the padding, kept whole
  // 15 '@' in all: 14 fields, then the extension.
  EXPECT_EQ(gmberton_image_name(bare, ".jpg"), "@0000001.00@12345678.00@@@@@@@@@@@@@.jpg");
  ImagePosition west;
  west.lon_deg = -0.5;
  west.lat_deg = -0.000001;  // rounds to zero: no sign, as Python prints 0.0
  EXPECT_EQ(gmberton_image_name(west, ".jpg"), "@0000000.00@0000000.00@@@000.00000@-0000.50000@@@@@@@@@.jpg");
}

TEST(GmbertonNames, AWrittenNameReadsBackToItself) {
  const std::string name = "@0585184.84@4477300.75@17@T@040.44366@-0079.99519@@@090@@@@@@.jpg";
  EXPECT_EQ(gmberton_image_name(position_of_gmberton_name(name), ".jpg"), name);
}

TEST(ImagePosition, Wgs84GetsZoneAndBand) {
  // GeographicLib's UTMUPS example: Baghdad 33.3 N 44.4 E is 38N 444140.54 3684706.36, band S (32..40 N).
  const ImagePosition p = position_of_wgs84(33.3, 44.4);
  EXPECT_EQ(p.utm_zone, 38);
  EXPECT_EQ(p.utm_letter, "S");
  EXPECT_NEAR(p.utm_east, 444140.545, 0.005);
  EXPECT_NEAR(p.utm_north, 3684706.356, 0.005);
  EXPECT_EQ(utm_band_letter(-37.8, 144.9, 55), "H");  // Melbourne, 55H
  EXPECT_EQ(utm_band_letter(-80.0, 0, 1), "C");
  EXPECT_EQ(utm_band_letter(83.9, 0, 1), "X");  // X spans 72..84 N
  EXPECT_EQ(utm_band_letter(0.0, 0, 31), "N");
  EXPECT_EQ(utm_band_letter(-0.1, 0, 31), "M");
}

TEST(DatasetPositions, GpsCsvAndGmbertonKeepTheirCoordinates) {
  TempDir dir;
  const fs::path gps = dir.path() / "gps";
  write_text(gps / "database.csv", "name,lat,lon,heading\nr0.jpg,33.3,44.4,10\nr1.jpg,33.3001,44.4,200\n");
  write_text(gps / "queries.csv", "q0.jpg,33.3,44.4\n");
  for (const char* n : {"database/r0.jpg", "database/r1.jpg", "queries/q0.jpg"}) pos_touch(gps / n);
  const Dataset d = load_dataset(gps);
  ASSERT_TRUE(d.positions);
  ASSERT_EQ(d.positions->refs.size(), 2u);
  ASSERT_EQ(d.positions->queries.size(), 1u);
  const ImagePosition& r0 = d.positions->refs[0];
  EXPECT_NEAR(r0.utm_east, 444140.545, 0.005);
  EXPECT_EQ(r0.utm_zone, 38);
  EXPECT_EQ(r0.utm_letter, "S");
  EXPECT_DOUBLE_EQ(*r0.lat_deg, 33.3);
  EXPECT_DOUBLE_EQ(*r0.lon_deg, 44.4);
  EXPECT_DOUBLE_EQ(*r0.heading_deg, 10);
  EXPECT_DOUBLE_EQ(*d.positions->refs[1].heading_deg, 200);
  EXPECT_FALSE(d.positions->queries[0].heading_deg);

  const fs::path gm = dir.path() / "gm";
  pos_touch(gm / "database" / "@0400010.00@5000000.00@31@U@45.1@2.2@@@@@@@@.jpg");
  pos_touch(gm / "queries" / "@0400005.00@5000000.00@@@@@@@@@@@@@.jpg");
  const Dataset g = load_dataset(gm);
  ASSERT_TRUE(g.positions);
  EXPECT_DOUBLE_EQ(g.positions->refs[0].utm_east, 400010.0);
  EXPECT_EQ(g.positions->refs[0].utm_zone, 31);
  EXPECT_EQ(g.positions->refs[0].utm_letter, "U");
  EXPECT_DOUBLE_EQ(*g.positions->refs[0].lat_deg, 45.1);
  EXPECT_FALSE(g.positions->queries[0].utm_zone);
  EXPECT_EQ(g.ground_truth.refs, (std::vector<std::vector<int>>{{0}}));  // 5 m apart
}

TEST(DatasetPositions, TemplateHasNone) {
  TempDir dir;
  pos_touch(dir.path() / "t" / "query" / "0.jpg");
  pos_touch(dir.path() / "t" / "ref" / "0.jpg");
  write_text(dir.path() / "t" / "ground_truth.csv", "query,refs\n0,0\n");
  EXPECT_FALSE(load_dataset(dir.path() / "t").positions);
}

TEST(LooseFolders, TwoFoldersLoadAsOneGmbertonDataset) {
  TempDir dir;
  const fs::path db = dir.path() / "sf" / "db", q = dir.path() / "sf" / "q";
  pos_touch(db / "@0400000.00@5000000.00@@@@@@@@@@@@@.jpg");
  pos_touch(db / "@0400100.00@5000000.00@@@@@@@@@@@@@.jpg");
  pos_touch(q / "@0400090.00@5000000.00@@@@@@@@@@@@@.jpg");
  DatasetLoadOptions options;
  options.database_dir = db;
  options.queries_dir = q;
  const Dataset d = load_dataset(loose_dataset_root(db, q), options);
  EXPECT_EQ(d.layout, "gmberton");
  EXPECT_EQ(d.name, "sf");  // the shared parent
  EXPECT_EQ(d.root, fs::absolute(dir.path() / "sf").lexically_normal());
  EXPECT_EQ(d.ground_truth.refs, (std::vector<std::vector<int>>{{1}}));
  // Folders of different parents: named after both, rooted where they meet.
  const fs::path q2 = dir.path() / "other" / "queries";
  pos_touch(q2 / "@0400001.00@5000000.00@@@@@@@@@@@@@.jpg");
  options.queries_dir = q2;
  const Dataset e = load_dataset(loose_dataset_root(db, q2), options);
  EXPECT_EQ(e.name, "db+queries");
  EXPECT_EQ(e.root, fs::absolute(dir.path()).lexically_normal());
  EXPECT_EQ(e.ground_truth.refs, (std::vector<std::vector<int>>{{0}}));
  options.queries_dir.clear();
  EXPECT_NE(error_of([&] { load_dataset(dir.path(), options); }).find("give both loose folders"), std::string::npos);
}

}  // namespace
}  // namespace vprbench
